// widgets/lipschitz-promise.ts — Level 1, "The Lipschitz promise": two probes over a box's field;
// the readout checks |f(p) − f(q)| ≤ |p − q| and each yellow circle of radius |f| stays off the box.
import { GLWidget, type ProgramSpec, type Target } from '../lib/widget.ts';
import { type Program, setUniforms } from '../lib/gl/program.ts';
import { PROMISE, promiseField, promiseSides, promiseStillColor } from '../lib/scenes/lipschitz-promise.ts';
import { paintPixels } from './parts/fallback.ts';
import scene from '../shaders/scenes/lipschitz-promise.frag';
import type { Schema } from '../lib/state.ts';
import type { Vec2 } from '../lib/vec.ts';
import { addReadout, formatFixed } from './parts/knobs.ts';
import { DragPoints } from './parts/drag-points.ts';

const { x, y } = PROMISE.pointRange;
const SCHEMA = {
    px: { kind: 'number', min: x[0], max: x[1], default: -1.25 },
    py: { kind: 'number', min: y[0], max: y[1], default: 0.55 },
    qx: { kind: 'number', min: x[0], max: x[1], default: 0.95 },
    qy: { kind: 'number', min: y[0], max: y[1], default: -0.6 },
} satisfies Schema;

const fixed3 = formatFixed(3);

export default class LipschitzPromise extends GLWidget<typeof SCHEMA> {
    private readonly values: HTMLOutputElement;
    private readonly promise: HTMLOutputElement;
    private readonly drag: DragPoints;

    constructor(figure: HTMLElement) {
        super(figure, SCHEMA);
        this.values = addReadout(this.parts.knobs, 'the field at both probes');
        this.promise = addReadout(this.parts.knobs, 'both sides of the Lipschitz promise');
        this.drag = new DragPoints(this.parts.canvas, {
            halfHeight: PROMISE.halfHeight,
            keyStep: 0.02,
            points: [
                { name: 'the probe p', get: () => this.p, set: ([px, py]) => this.set({ px, py }) },
                { name: 'the probe q', get: () => this.q, set: ([qx, qy]) => this.set({ qx, qy }) },
            ],
            onSelectionChange: () => this.invalidate(),
        });
        this.stateChanged();
    }

    private get p(): Vec2 {
        return [this.state.px, this.state.py];
    }

    private get q(): Vec2 {
        return [this.state.qx, this.state.qy];
    }

    protected override stateChanged(): void {
        this.values.textContent = `f(p) = ${fixed3(promiseField(this.p))} · f(q) = ${fixed3(promiseField(this.q))}`;
        const { change, distance } = promiseSides(this.p, this.q);
        this.promise.textContent = `|f(p) − f(q)| = ${fixed3(change)} ${change <= distance ? '≤' : '>'} |p − q| = ${fixed3(distance)}`;
    }

    protected programSpec(): ProgramSpec {
        return { scene, defines: {} };
    }

    protected draw(gl: WebGL2RenderingContext, program: Program, target: Target): void {
        setUniforms(gl, program, { u_resolution: [target.width, target.height], u_p: this.p, u_q: this.q, u_ringed: this.drag.ringed });
        gl.drawArrays(gl.TRIANGLES, 0, 3);
    }

    protected override drawFallback(context: CanvasRenderingContext2D, width: number, height: number): void {
        paintPixels(context, width, height, (fragCoord) => promiseStillColor(fragCoord, [width, height], this.p, this.q));
    }
}
