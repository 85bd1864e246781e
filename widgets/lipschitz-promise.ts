// widgets/lipschitz-promise.ts — Level 1, "The Lipschitz promise": two probes over a box's field;
// the readout checks |f(p) − f(q)| ≤ |p − q| and each yellow circle of radius |f| stays off the box.
import { FullscreenWidget } from './base/fullscreen-widget.ts';
import { PROMISE, PROMISE_SCHEMA, promiseField, promiseSides, promiseStillColor } from '../lib/scenes/lipschitz-promise.ts';
import { formatFixed } from '../lib/format.ts';
import type { Vec2 } from '../lib/vec.ts';
import scene from '../shaders/scenes/lipschitz-promise.frag';
import { addReadout } from './parts/knobs.ts';
import type { DragPoints } from './parts/drag-points.ts';
import { PointLabels } from './parts/point-labels.ts';
import { showText } from './parts/figure.ts';

const fixed3 = formatFixed(3);

export default class LipschitzPromise extends FullscreenWidget<typeof PROMISE_SCHEMA> {
    private readonly values: HTMLOutputElement;
    private readonly promise: HTMLOutputElement;
    private readonly drag: DragPoints;
    private readonly names: PointLabels;

    constructor(figure: HTMLElement) {
        super(figure, scene, PROMISE_SCHEMA);
        this.values = addReadout(this.parts.knobs, 'the field at both probes');
        this.promise = addReadout(this.parts.knobs, 'both sides of the Lipschitz promise');
        this.drag = this.addDragPoints(PROMISE.halfHeight, [
            { name: 'the probe p', get: () => this.p, set: ([px, py]) => this.set({ px, py }) },
            { name: 'the probe q', get: () => this.q, set: ([qx, qy]) => this.set({ qx, qy }) },
        ]);
        this.names = new PointLabels(this.parts.stage, ['p', 'q'], PROMISE.halfHeight);
    }

    private get p(): Vec2 {
        return [this.state.px, this.state.py];
    }

    private get q(): Vec2 {
        return [this.state.qx, this.state.qy];
    }

    protected override showReadouts(): void {
        showText(this.values, `f(p) = ${fixed3(promiseField(this.p))} · f(q) = ${fixed3(promiseField(this.q))}`);
        const { change, distance } = promiseSides(this.p, this.q);
        showText(this.promise, `|f(p) − f(q)| = ${fixed3(change)} ${change <= distance ? '≤' : '>'} |p − q| = ${fixed3(distance)}`);
    }

    protected uniforms() {
        return { u_p: this.p, u_q: this.q, u_ringed: this.drag.ringed };
    }

    /** The names follow the probes at every draw, which a resize also asks for. */
    protected override drawOverlay(): void {
        this.names.place([this.p, this.q]);
    }

    protected override stillColor(fragCoord: Vec2, resolution: Vec2) {
        return promiseStillColor(fragCoord, resolution, this.p, this.q);
    }
}
