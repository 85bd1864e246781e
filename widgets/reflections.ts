// widgets/reflections.ts — Level 5, "Reflections: march again": a mirror sphere among marched
// shapes, every hit marching on along reflect(rd, n) up to the bounce count; each bounce's cost
// counted on the GPU, the start offset that keeps a ray from finding its own surface, and the
// sphere found by its quadratic instead of by marching, with the evaluations that saves.
import { GLWidget, type ProgramSpec, type Target } from '../lib/widget.ts';
import { type Program, setUniforms } from '../lib/gl/program.ts';
import { REFLECTIONS, reflectionsColor } from '../lib/scenes/reflections.ts';
import { screenUv } from '../lib/scenes/first-light.ts';
import type { Schema } from '../lib/state.ts';
import scene from '../shaders/scenes/reflections.frag';
import { CostBars } from './parts/cost-bars.ts';
import { paintCoarse } from './parts/coarse-still.ts';
import { channelMeans } from './parts/gpu-count.ts';
import { type Slider, addReadout, addSlider, addToggle, formatExponent } from './parts/knobs.ts';
import { marchDefines } from './parts/march-knobs.ts';
import { Settle } from './parts/settle.ts';

const SCHEMA = {
    bounces: { kind: 'number', min: 0, max: REFLECTIONS.maxBounces, default: 2, integer: true },
    offset: { kind: 'number', min: 0, max: 0.01, default: 2e-3 },
    traced: { kind: 'boolean', default: false },
} satisfies Schema;

/** The GPU count is made on a small target: the means barely depend on the resolution. */
const COUNT_SIZE = [120, 60] as const;
// Without WebGL2 the twin traces every bounce on the CPU: about this many pixels, scaled up.
const FALLBACK_PIXELS = 2_000;
const SEGMENTS = ['primary ray', 'bounce 1', 'bounce 2', 'bounce 3'];

/** Mean evaluations of the field per pixel, per segment of the ray (primary, bounces 1–3). */
export type BounceCost = [number, number, number, number];

export default class Reflections extends GLWidget<typeof SCHEMA> {
    private readonly settle = new Settle(() => this.rest(), () => this.visible);
    private readonly bounceSlider: Slider;
    private readonly offsetSlider: Slider;
    private readonly tracedToggle: HTMLInputElement;
    private readonly bars: CostBars;
    private readonly comparison: HTMLOutputElement;

    constructor(figure: HTMLElement) {
        super(figure, SCHEMA);
        const knobs = this.parts.knobs;
        this.bounceSlider = addSlider(knobs, {
            label: 'bounces', description: 'how many times a ray may reflect', ...SCHEMA.bounces, step: 1,
            value: this.state.bounces, format: (x) => String(Math.round(x)), onInput: (bounces) => this.set({ bounces }),
        });
        this.offsetSlider = addSlider(knobs, {
            label: 'start offset', description: 'how far above the surface a reflected ray starts', ...SCHEMA.offset, step: 1e-4,
            value: this.state.offset, format: (x) => (x === 0 ? '0' : formatExponent(x)), onInput: (offset) => this.set({ offset }),
        });
        this.tracedToggle = addToggle(knobs, 'big sphere traced', this.state.traced, (traced) => this.set({ traced }));
        this.bars = new CostBars(knobs, 'evaluations of the field per pixel, counted on the GPU', SEGMENTS);
        this.comparison = addReadout(knobs, 'evaluations per pixel with the sphere marched and traced');
        this.comparison.setAttribute('aria-live', 'polite');
        this.stateChanged();
    }

    /** Each segment's mean evaluations per pixel, counted on the GPU, with the sphere marched or traced. */
    countEvaluations(traced: boolean): BounceCost {
        return channelMeans(this.renderPixels(...COUNT_SIZE, { float: true, defines: { COST_OUTPUT: true, SPHERE_TRACED: traced } }));
    }

    override set(patch: Parameters<GLWidget<typeof SCHEMA>['set']>[0]): void {
        super.set(patch);
        this.settle.moved();
    }

    protected override setup(): void {
        this.showCounts();
    }

    protected override stateChanged(): void {
        this.bounceSlider.set(this.state.bounces);
        this.offsetSlider.set(this.state.offset);
        this.tracedToggle.checked = this.state.traced;
    }

    protected override resolutionScale(): number {
        return this.settle.scale;
    }

    protected programSpec(): ProgramSpec {
        return { scene, defines: { ...marchDefines(REFLECTIONS.march), SPHERE_TRACED: this.state.traced } };
    }

    protected draw(gl: WebGL2RenderingContext, program: Program, target: Target): void {
        setUniforms(gl, program, { u_resolution: [target.width, target.height], u_bounces: this.state.bounces, u_offset: this.state.offset });
        gl.drawArrays(gl.TRIANGLES, 0, 3);
        // Only a frame on the canvas (the default framebuffer) counts as one the reader saw.
        if (gl.getParameter(gl.FRAMEBUFFER_BINDING) === null) this.settle.drew();
    }

    protected override drawFallback(context: CanvasRenderingContext2D, width: number, height: number): void {
        paintCoarse(context, width, height, FALLBACK_PIXELS, (fragCoord, resolution) => reflectionsColor(screenUv(fragCoord, resolution), this.state));
    }

    /** The knobs rested: count again (the count's render asks for the full-resolution frame). */
    private rest(): void {
        this.showCounts();
        this.invalidate();
    }

    private showCounts(): void {
        if (!this.gl || this.gl.isContextLost()) return;
        const marched = this.countEvaluations(false);
        const traced = this.countEvaluations(true);
        const shown = this.state.traced ? traced : marched;
        this.bars.show(shown.map((v, i) => (i <= this.state.bounces ? v : null)), (x) => x.toFixed(1));
        const total = (cost: BounceCost) => cost.reduce((sum, v) => sum + v, 0);
        const saved = 1 - total(traced) / total(marched);
        this.comparison.textContent = `${total(marched).toFixed(1)} evaluations per pixel with the sphere marched, ` +
            `${total(traced).toFixed(1)} with it traced: ${(100 * saved).toFixed(0)}\u00a0% saved.`;
    }
}
