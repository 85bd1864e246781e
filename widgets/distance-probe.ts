// widgets/distance-probe.ts — Level 1, "One number per point": drag a probe over a circle's field;
// the readout gives f(p), the yellow ruler runs to the nearest boundary point, the faint ring is the
// probe's level set.
import { FullscreenWidget } from './base/fullscreen-widget.ts';
import { PROBE, PROBE_SCHEMA, nearestOnCircle, probeField, probeStillColor } from '../lib/scenes/distance-probe.ts';
import { formatFixed } from '../lib/format.ts';
import type { Vec2 } from '../lib/vec.ts';
import scene from '../shaders/scenes/distance-probe.frag';
import { addReadout } from './parts/knobs.ts';
import type { DragPoints } from './parts/drag-points.ts';
import { showText } from './parts/figure.ts';

const fixed3 = formatFixed(3);

export default class DistanceProbe extends FullscreenWidget<typeof PROBE_SCHEMA> {
    private readonly value: HTMLOutputElement;
    private readonly ruler: HTMLOutputElement;
    private readonly drag: DragPoints;

    constructor(figure: HTMLElement) {
        super(figure, scene, PROBE_SCHEMA);
        this.bindSlider('radius');
        this.value = addReadout(this.parts.knobs, 'the field at the probe');
        this.ruler = addReadout(this.parts.knobs, 'the ruler to the nearest boundary point');
        this.drag = this.addDragPoints(PROBE.halfHeight, [{ name: 'the probe p', get: () => this.probe, set: ([px, py]) => this.set({ px, py }) }]);
    }

    private get probe(): Vec2 {
        return [this.state.px, this.state.py];
    }

    protected override showReadouts(): void {
        const f = probeField(this.probe, this.state.radius);
        const nearest = nearestOnCircle(this.probe, this.state.radius);
        // The words follow the number shown: a value that shows as 0.000 is on the boundary.
        const shown = fixed3(f);
        const where = Number(shown) === 0 ? 'on the boundary' : f < 0 ? 'inside' : 'outside';
        showText(this.value, `p = (${fixed3(this.state.px)}, ${fixed3(this.state.py)}) · f(p) = ${shown}, ${where}`);
        const length = Math.hypot(this.state.px - nearest[0], this.state.py - nearest[1]);
        showText(this.ruler, `ruler to (${fixed3(nearest[0])}, ${fixed3(nearest[1])}): length ${fixed3(length)}`);
    }

    protected uniforms() {
        return { u_radius: this.state.radius, u_probe: this.probe, u_nearest: nearestOnCircle(this.probe, this.state.radius), u_ringed: this.drag.ringed };
    }

    protected override stillColor(fragCoord: Vec2, resolution: Vec2) {
        return probeStillColor(fragCoord, resolution, this.probe, this.state.radius);
    }
}
