// widgets/generative-art.ts — Level 2, "A field of your own": five knobs over one field built from
// the level's algebra; the figure's Save PNG keeps the picture.
import { GLWidget, type ProgramSpec, type Target } from '../lib/widget.ts';
import { type Program, setUniforms } from '../lib/gl/program.ts';
import { ART, type ArtState, artStillColor } from '../lib/scenes/generative-art.ts';
import { paintPixels } from './parts/fallback.ts';
import scene from '../shaders/scenes/generative-art.frag';
import type { Schema } from '../lib/state.ts';
import { type Slider, addSlider, formatFixed } from './parts/knobs.ts';

const { period, blend, warp, rings, hue } = ART.ranges;
const SCHEMA = {
    period: { kind: 'number', min: period[0], max: period[1], default: 0.6 },
    blend: { kind: 'number', min: blend[0], max: blend[1], default: 0.25 },
    warp: { kind: 'number', min: warp[0], max: warp[1], default: 0.15 },
    rings: { kind: 'number', min: rings[0], max: rings[1], default: 12, integer: true },
    hue: { kind: 'number', min: hue[0], max: hue[1], default: 0.6 },
} satisfies Schema;

const KNOBS: { key: keyof ArtState; label: string; description: string; step: number; digits: number }[] = [
    { key: 'period', label: 'cell', description: 'size of the repeated cell', step: 0.01, digits: 2 },
    { key: 'blend', label: 'k', description: 'blend radius of the smooth union', step: 0.01, digits: 2 },
    { key: 'warp', label: 'wave a', description: 'amplitude of the wave', step: 0.01, digits: 2 },
    { key: 'rings', label: 'rings', description: 'contour bands per unit of distance', step: 1, digits: 0 },
    { key: 'hue', label: 'hue', description: 'where the palette starts', step: 0.01, digits: 2 },
];

export default class GenerativeArt extends GLWidget<typeof SCHEMA> {
    private readonly sliders: Slider[];

    constructor(figure: HTMLElement) {
        super(figure, SCHEMA);
        this.sliders = KNOBS.map(({ key, label, description, step, digits }) => addSlider(this.parts.knobs, {
            label, description, ...SCHEMA[key], step, value: this.state[key], format: formatFixed(digits),
            onInput: (value) => this.set({ [key]: value }),
        }));
    }

    protected override stateChanged(): void {
        KNOBS.forEach(({ key }, i) => this.sliders[i].set(this.state[key]));
    }

    protected programSpec(): ProgramSpec {
        return { scene, defines: {} };
    }

    protected draw(gl: WebGL2RenderingContext, program: Program, target: Target): void {
        const s = this.state;
        setUniforms(gl, program, {
            u_resolution: [target.width, target.height],
            u_period: s.period, u_blend: s.blend, u_warp: s.warp, u_rings: s.rings, u_hue: s.hue,
        });
        gl.drawArrays(gl.TRIANGLES, 0, 3);
    }

    protected override drawFallback(context: CanvasRenderingContext2D, width: number, height: number): void {
        paintPixels(context, width, height, (fragCoord) => artStillColor(fragCoord, [width, height], this.state));
    }
}
