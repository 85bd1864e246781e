// widgets/distance-probe.ts — Level 1, "One number per point": drag a probe over a circle's field;
// the readout gives f(p), the yellow ruler runs to the nearest boundary point, the faint ring is the
// probe's level set.
import { GLWidget, type ProgramSpec, type Target } from '../lib/widget.ts';
import { type Program, setUniforms } from '../lib/gl/program.ts';
import { PROBE, nearestOnCircle, probeField, probeStillColor } from '../lib/scenes/distance-probe.ts';
import { paintPixels } from './parts/fallback.ts';
import scene from '../shaders/scenes/distance-probe.frag';
import type { Schema } from '../lib/state.ts';
import type { Vec2 } from '../lib/vec.ts';
import { type Slider, addReadout, addSlider, formatFixed } from './parts/knobs.ts';
import { DragPoints } from './parts/drag-points.ts';

const SCHEMA = {
    px: { kind: 'number', min: PROBE.probeRange.x[0], max: PROBE.probeRange.x[1], default: 1.1 },
    py: { kind: 'number', min: PROBE.probeRange.y[0], max: PROBE.probeRange.y[1], default: 0.45 },
    radius: { kind: 'number', min: PROBE.radiusRange[0], max: PROBE.radiusRange[1], default: 0.6 },
} satisfies Schema;

const fixed3 = formatFixed(3);

export default class DistanceProbe extends GLWidget<typeof SCHEMA> {
    private readonly slider: Slider;
    private readonly value: HTMLOutputElement;
    private readonly ruler: HTMLOutputElement;
    private readonly drag: DragPoints;

    constructor(figure: HTMLElement) {
        super(figure, SCHEMA);
        this.slider = addSlider(this.parts.knobs, {
            label: 'r', description: 'radius of the circle', ...SCHEMA.radius, step: 0.01, value: this.state.radius,
            format: formatFixed(2), onInput: (radius) => this.set({ radius }),
        });
        this.value = addReadout(this.parts.knobs, 'the field at the probe');
        this.ruler = addReadout(this.parts.knobs, 'the ruler to the nearest boundary point');
        this.drag = new DragPoints(this.parts.canvas, {
            halfHeight: PROBE.halfHeight,
            keyStep: 0.02,
            points: [{ name: 'the probe p', get: () => this.probe, set: ([px, py]) => this.set({ px, py }) }],
            onSelectionChange: () => this.invalidate(),
        });
        this.stateChanged();
    }

    private get probe(): Vec2 {
        return [this.state.px, this.state.py];
    }

    protected override stateChanged(): void {
        this.slider.set(this.state.radius);
        const f = probeField(this.probe, this.state.radius);
        const nearest = nearestOnCircle(this.probe, this.state.radius);
        const where = f < 0 ? 'inside' : f > 0 ? 'outside' : 'on the circle';
        this.value.textContent = `p = (${fixed3(this.state.px)}, ${fixed3(this.state.py)}) · f(p) = ${fixed3(f)}, ${where}`;
        const length = Math.hypot(this.state.px - nearest[0], this.state.py - nearest[1]);
        this.ruler.textContent = `ruler to (${fixed3(nearest[0])}, ${fixed3(nearest[1])}): length ${fixed3(length)}`;
    }

    protected programSpec(): ProgramSpec {
        return { scene, defines: {} };
    }

    protected draw(gl: WebGL2RenderingContext, program: Program, target: Target): void {
        setUniforms(gl, program, {
            u_resolution: [target.width, target.height],
            u_radius: this.state.radius,
            u_probe: this.probe,
            u_nearest: nearestOnCircle(this.probe, this.state.radius),
            u_ringed: this.drag.ringed,
        });
        gl.drawArrays(gl.TRIANGLES, 0, 3);
    }

    protected override drawFallback(context: CanvasRenderingContext2D, width: number, height: number): void {
        paintPixels(context, width, height, (fragCoord) => probeStillColor(fragCoord, [width, height], this.probe, this.state.radius));
    }
}
