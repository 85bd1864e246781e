// widgets/reflections.ts — Level 5, "Reflections: march again": a mirror sphere among marched
// shapes, every hit marching on along reflect(rd, n) up to the bounce count; each bounce's cost
// counted on the GPU, the start offset that keeps a ray from finding its own surface, and the
// sphere found by its quadratic instead of by marching, with the evaluations that saves.
import { FullscreenWidget } from './base/fullscreen-widget.ts';
import { REFLECTIONS, REFLECTIONS_SCHEMA, reflectionsColor } from '../lib/scenes/reflections.ts';
import { screenUv } from '../lib/scenes/first-light.ts';
import { marchDefines } from '../lib/march-knobs.ts';
import type { StateOf } from '../lib/state.ts';
import type { Vec2 } from '../lib/vec.ts';
import scene from '../shaders/scenes/reflections.frag';
import { CostBars } from './parts/cost-bars.ts';
import { channelMeans } from './parts/gpu-count.ts';
import { addReadout } from './parts/knobs.ts';
import { FrameGovernor } from './parts/frame-governor.ts';
import { showText } from './parts/figure.ts';

/** The GPU count is made on a small target: the means barely depend on the resolution. */
const COUNT_SIZE = [120, 60] as const;
// Without WebGL2 the twin traces every bounce on the CPU: about this many pixels, scaled up.
const FALLBACK_PIXELS = 2_000;
const SEGMENTS = ['primary ray', 'bounce 1', 'bounce 2', 'bounce 3'];

/** Mean evaluations of the field per pixel, per segment of the ray (primary, bounces 1–3). */
export type BounceCost = [number, number, number, number];

export default class Reflections extends FullscreenWidget<typeof REFLECTIONS_SCHEMA> {
    protected override readonly governor = new FrameGovernor(() => this.invalidate(), () => this.showCounts());
    private readonly bars: CostBars;
    private readonly comparison: HTMLOutputElement;
    private gl: WebGL2RenderingContext | null = null;

    constructor(figure: HTMLElement) {
        super(figure, scene, REFLECTIONS_SCHEMA);
        const knobs = this.parts.knobs;
        this.bindSlider('bounces');
        this.bindSlider('offset');
        this.bindToggle('traced');
        this.bars = new CostBars(knobs, 'evaluations of the field per pixel, counted on the GPU', SEGMENTS);
        this.comparison = addReadout(knobs, 'evaluations per pixel with the sphere marched and traced');
        this.comparison.setAttribute('aria-live', 'polite');
    }

    /** Each segment's mean evaluations per pixel, counted on the GPU, with the sphere marched or traced. */
    countEvaluations(traced: boolean): BounceCost {
        return channelMeans(this.renderPixels(...COUNT_SIZE, { float: true, defines: { COST_OUTPUT: true, SPHERE_TRACED: traced } }));
    }

    /** Every change the reader makes is motion: the governor may draw it smaller until the knobs rest, then counts again. */
    override set(patch: Partial<StateOf<typeof REFLECTIONS_SCHEMA>> | Record<string, unknown>): void {
        super.set(patch);
        this.governor.moved();
    }

    protected override setup(gl: WebGL2RenderingContext): void {
        this.gl = gl;
        this.showCounts();
    }

    protected override defines() {
        return { ...marchDefines(REFLECTIONS.march), SPHERE_TRACED: this.state.traced };
    }

    protected uniforms() {
        return { u_bounces: this.state.bounces, u_offset: this.state.offset };
    }

    protected override stillColor(fragCoord: Vec2, resolution: Vec2) {
        return reflectionsColor(screenUv(fragCoord, resolution), this.state);
    }

    protected override stillPixels(): number {
        return FALLBACK_PIXELS;
    }

    private showCounts(): void {
        if (!this.gl || this.gl.isContextLost()) return;
        const marched = this.countEvaluations(false);
        const traced = this.countEvaluations(true);
        const shown = this.state.traced ? traced : marched;
        this.bars.show(shown.map((v, i) => (i <= this.state.bounces ? v : null)), (x) => x.toFixed(1));
        const total = (cost: BounceCost) => cost.reduce((sum, v) => sum + v, 0);
        const saved = 1 - total(traced) / total(marched);
        showText(this.comparison, `${total(marched).toFixed(1)} evaluations per pixel with the sphere marched, ` +
            `${total(traced).toFixed(1)} with it traced: ${(100 * saved).toFixed(0)}\u00a0% saved.`);
    }
}
