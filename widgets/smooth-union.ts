// widgets/smooth-union.ts — Level 2, "The smooth minimum": the same two circles joined by min (a
// crease) and by opSmoothUnion (a blend), with the blend radius k on a slider.
import { GLWidget, type ProgramSpec, type Target } from '../lib/widget.ts';
import { type Program, setUniforms } from '../lib/gl/program.ts';
import { SMOOTH, smoothStillColor } from '../lib/scenes/smooth-union.ts';
import { paintPixels } from './parts/fallback.ts';
import { operatorLabels } from '../lib/ops.ts';
import scene from '../shaders/scenes/smooth-union.frag';
import type { Schema } from '../lib/state.ts';
import { type Slider, addReadout, addSlider, formatFixed } from './parts/knobs.ts';

const SCHEMA = {
    k: { kind: 'number', min: SMOOTH.kRange[0], max: SMOOTH.kRange[1], default: 0.3 },
} satisfies Schema;

export default class SmoothUnion extends GLWidget<typeof SCHEMA> {
    private readonly slider: Slider;
    private readonly readout: HTMLOutputElement;

    constructor(figure: HTMLElement) {
        super(figure, SCHEMA);
        this.slider = addSlider(this.parts.knobs, {
            label: 'k', description: 'blend radius of the smooth minimum', ...SCHEMA.k, step: 0.01, value: this.state.k,
            format: formatFixed(2), onInput: (k) => this.set({ k }),
        });
        this.readout = addReadout(this.parts.knobs, 'what the blend does');
        this.stateChanged();
    }

    protected override stateChanged(): void {
        const { k } = this.state;
        this.slider.set(k);
        const label = operatorLabels.opSmoothUnion;
        this.readout.textContent = `left: min(a, b) · right: opSmoothUnion(a, b, ${formatFixed(2)(k)}), ${label.kind}, L = ${label.lipschitz} · ` +
            `it blends where |a − b| < k and lowers the field by up to k/4 = ${formatFixed(3)(k / 4)}`;
    }

    protected programSpec(): ProgramSpec {
        return { scene, defines: {} };
    }

    protected draw(gl: WebGL2RenderingContext, program: Program, target: Target): void {
        setUniforms(gl, program, { u_resolution: [target.width, target.height], u_k: this.state.k });
        gl.drawArrays(gl.TRIANGLES, 0, 3);
    }

    protected override drawFallback(context: CanvasRenderingContext2D, width: number, height: number): void {
        paintPixels(context, width, height, (fragCoord) => smoothStillColor(fragCoord, [width, height], this.state.k));
    }
}
