// widgets/fractals.ts — Level 5, "Fields that outrun geometry": the Mandelbulb and the Menger
// sponge marched per pixel, with their iterations, the bulb's power and step factor, a bounding
// volume to skip empty space, Level 3's step-cost view, and the evaluations per pixel counted on the GPU.
import { FullscreenWidget } from './base/fullscreen-widget.ts';
import { glslFloat } from '../lib/glsl/compose.ts';
import { MANDELBULB_LIPSCHITZ } from '../lib/fractals.ts';
import { FRACTALS, FRACTALS_SCHEMA, type FractalView, type Orbit, distanceOutside, eyeInSolid, fractalColor, lipschitzOf, orbitEye } from '../lib/scenes/fractals.ts';
import { screenUv } from '../lib/scenes/first-light.ts';
import { marchDefines } from '../lib/march-knobs.ts';
import type { StateOf } from '../lib/state.ts';
import type { Vec2 } from '../lib/vec.ts';
import scene from '../shaders/scenes/fractals.frag';
import { CostLegend } from './parts/cost-legend.ts';
import { channelMeans, shareOf } from './parts/gpu-count.ts';
import { type Slider, addButton, addReadout } from './parts/knobs.ts';
import { addOrbitDrag, yawPitchOrbit } from './parts/orbit-drag.ts';
import { FrameGovernor } from './parts/frame-governor.ts';
import { element, showText } from './parts/figure.ts';

/** The GPU count is made on a small target: the mean barely depends on the resolution. */
const COUNT_SIZE = [96, 48] as const;
// Without WebGL2 the twin marches the fractal in float64 on the CPU: about this many pixels, scaled up.
const FALLBACK_PIXELS = 2_000;
const SLIDER_KEYS = ['power', 'bulbIterations', 'spongeIterations', 'lipschitz', 'distance'] as const;
const BULB_ONLY: readonly string[] = ['power', 'bulbIterations', 'lipschitz'];

export default class Fractals extends FullscreenWidget<typeof FRACTALS_SCHEMA> {
    protected override readonly governor = new FrameGovernor(() => this.invalidate(), () => this.showCount());
    private readonly sliders = {} as Record<(typeof SLIDER_KEYS)[number], Slider>;
    private readonly legend: CostLegend;
    private readonly label: HTMLOutputElement;
    private readonly cost: HTMLOutputElement;
    /** Over the picture while the camera stands in the solid: why it is one colour, and the way out. */
    private readonly insideNote = element('div', 'stage-message stage-note-strip stage-inside');
    private readonly insideText = element('p');
    private readonly stepOut: HTMLButtonElement;
    private gl: WebGL2RenderingContext | null = null;

    constructor(figure: HTMLElement) {
        super(figure, scene, FRACTALS_SCHEMA);
        const knobs = this.parts.knobs;
        this.bindChoice('fractal');
        for (const key of SLIDER_KEYS) this.sliders[key] = this.bindSlider(key);
        this.bindToggle('bounding');
        this.bindToggle('stepCost');
        this.legend = new CostLegend(knobs);
        this.label = addReadout(knobs, 'the field and its label');
        this.cost = addReadout(knobs, 'evaluations of the field per pixel, counted on the GPU');
        this.cost.setAttribute('aria-live', 'polite');
        this.parts.canvas.setAttribute('aria-label', `${this.parts.canvas.getAttribute('aria-label')}: drag to turn the camera, or use the arrow keys; the wheel, a pinch, + and − move it nearer and farther`);
        addOrbitDrag(this.parts.canvas, yawPitchOrbit(() => this.orbit, (orbit) => this.set(orbit)));
        this.insideNote.hidden = true;
        this.insideNote.setAttribute('role', 'status');
        this.insideNote.append(this.insideText);
        this.stepOut = addButton(this.insideNote, 'Step back out', () => this.set({ distance: distanceOutside(this.view, this.orbit) }));
        this.parts.stage.append(this.insideNote);
    }

    get orbit(): Orbit {
        return { yaw: this.state.yaw, pitch: this.state.pitch, distance: this.state.distance };
    }

    get view(): FractalView {
        const menger = this.state.fractal === 'menger';
        return {
            fractal: this.state.fractal, power: this.state.power, bounding: this.state.bounding, lipschitz: this.state.lipschitz,
            iterations: menger ? this.state.spongeIterations : this.state.bulbIterations,
        };
    }

    /** The mean evaluations per pixel and the share of pixels out of steps, counted on the GPU now. */
    countEvaluations(): { evaluations: number; outOfSteps: number } {
        const raw = this.renderPixels(...COUNT_SIZE, { float: true, defines: { RAW_OUTPUT: true } });
        return { evaluations: channelMeans(raw)[1], outOfSteps: shareOf(raw, 2, 3) };
    }

    /** Every change the reader makes is motion: the governor may draw it smaller until the knobs rest, then counts again. */
    override set(patch: Partial<StateOf<typeof FRACTALS_SCHEMA>> | Record<string, unknown>): void {
        super.set(patch);
        this.governor.moved();
    }

    protected override setup(gl: WebGL2RenderingContext): void {
        this.gl = gl;
        this.showCount();
    }

    /** The fractal's own knobs show at once, as every control does: a Tab pressed next finds them. */
    protected override stateChanged(): void {
        const menger = this.state.fractal === 'menger';
        for (const [key, slider] of Object.entries(this.sliders)) {
            slider.input.parentElement!.hidden = key === 'spongeIterations' ? !menger : BULB_ONLY.includes(key) && menger;
        }
    }

    protected override showReadouts(): void {
        this.legend.show(this.state.stepCost, FRACTALS.march.maxSteps);
        // The lit picture needs no key; the step-cost view does.
        this.legend.root.hidden = !this.state.stepCost;
        showText(this.label, this.state.fractal === 'menger'
            ? 'f = the cube’s distance after the folds, ÷ 3 per fold · a bound, L = 1: each step is f'
            : `f = 0.5·log(r)·r/dr · not a bound (|∇f| up to ${MANDELBULB_LIPSCHITZ} just outside): each step is f / ${this.state.lipschitz.toFixed(2)}`);
        this.showInside();
    }

    private showInside(): void {
        const inside = eyeInSolid(this.view, this.orbit);
        this.insideNote.hidden = !inside;
        if (!inside) return;
        const name = this.state.fractal === 'menger' ? 'sponge' : 'bulb';
        showText(this.insideText, `The camera is inside the ${name}: every ray starts in the solid and stops at its first step (t = 0), so every pixel is the same colour.`);
        showText(this.stepOut, `Step back out to ${distanceOutside(this.view, this.orbit).toFixed(2)}`);
    }

    protected override defines() {
        return {
            MAP_LIPSCHITZ: glslFloat(lipschitzOf(this.view)),
            ...marchDefines(FRACTALS.march),
            FRACTAL_MENGER: this.state.fractal === 'menger',
            BOUNDING_VOLUME: this.state.bounding,
            STEP_COST_VIEW: this.state.stepCost,
        };
    }

    protected uniforms() {
        return { u_eye: orbitEye(this.orbit), u_power: this.state.power, u_iterations: this.view.iterations };
    }

    protected override stillColor(fragCoord: Vec2, resolution: Vec2) {
        return fractalColor(this.view, this.orbit, screenUv(fragCoord, resolution));
    }

    protected override stillPixels(): number {
        return FALLBACK_PIXELS;
    }

    private showCount(): void {
        if (!this.gl || this.gl.isContextLost()) return;
        const { evaluations, outOfSteps } = this.countEvaluations();
        showText(this.cost, `${evaluations.toFixed(1)} evaluations of the field per pixel (counted on the GPU)` +
            (outOfSteps > 0 ? `; ${(100 * outOfSteps).toFixed(1)} % of pixels out of steps` : ''));
    }
}
