// widgets/fractals.ts — Level 5, "Fields that outrun geometry": the Mandelbulb and the Menger
// sponge marched per pixel, with their iterations, the bulb's power and step factor, a bounding
// volume to skip empty space, Level 3's step-cost view, and the evaluations per pixel counted on the GPU.
import { GLWidget, type ProgramSpec, type Target } from '../lib/widget.ts';
import { type Program, setUniforms } from '../lib/gl/program.ts';
import { glslFloat } from '../lib/glsl/compose.ts';
import { MANDELBULB_LIPSCHITZ } from '../lib/fractals.ts';
import { FRACTALS, type Fractal, type FractalView, type Orbit, fractalColor, lipschitzOf, orbitEye } from '../lib/scenes/fractals.ts';
import { screenUv } from '../lib/scenes/first-light.ts';
import type { Schema } from '../lib/state.ts';
import scene from '../shaders/scenes/fractals.frag';
import { type Choice, addChoice } from './parts/choice.ts';
import { CostLegend } from './parts/cost-legend.ts';
import { paintCoarse } from './parts/coarse-still.ts';
import { channelMeans, shareOf } from './parts/gpu-count.ts';
import { type Slider, addReadout, addSlider, addToggle, formatFixed } from './parts/knobs.ts';
import { marchDefines } from './parts/march-knobs.ts';
import { addOrbitDrag } from './parts/orbit-drag.ts';
import { Settle } from './parts/settle.ts';

const FRACTAL_NAMES: readonly Fractal[] = ['mandelbulb', 'menger'];
const SCHEMA = {
    fractal: { kind: 'choice', options: FRACTAL_NAMES, default: 'mandelbulb' as Fractal },
    power: { kind: 'number', min: 1, max: 16, default: 8 },
    bulbIterations: { kind: 'number', min: 1, max: 15, default: 8, integer: true },
    spongeIterations: { kind: 'number', min: 1, max: 6, default: 4, integer: true },
    lipschitz: { kind: 'number', min: 1, max: 4, default: 1.25 },
    bounding: { kind: 'boolean', default: true },
    stepCost: { kind: 'boolean', default: false },
    yaw: { kind: 'number', min: -Math.PI, max: Math.PI, default: 0.6 },
    pitch: { kind: 'number', min: -1.45, max: 1.45, default: 0.45 },
    distance: { kind: 'number', min: 0.3, max: 5, default: 2.7 },
} satisfies Schema;

/** The GPU count is made on a small target: the mean barely depends on the resolution. */
const COUNT_SIZE = [96, 48] as const;
// Without WebGL2 the twin marches the fractal in float64 on the CPU: about this many pixels, scaled up.
const FALLBACK_PIXELS = 2_000;

export default class Fractals extends GLWidget<typeof SCHEMA> {
    private readonly settle = new Settle(() => this.rest(), () => this.visible);
    private readonly choice: Choice<Fractal>;
    private readonly sliders: Record<'power' | 'bulbIterations' | 'spongeIterations' | 'lipschitz' | 'distance', Slider>;
    private readonly toggles: Record<'bounding' | 'stepCost', HTMLInputElement>;
    private readonly legend: CostLegend;
    private readonly label: HTMLOutputElement;
    private readonly cost: HTMLOutputElement;

    constructor(figure: HTMLElement) {
        super(figure, SCHEMA);
        const knobs = this.parts.knobs;
        this.choice = addChoice(knobs, 'fractal', [{ value: 'mandelbulb', label: 'Mandelbulb' }, { value: 'menger', label: 'Menger sponge' }],
            this.state.fractal, (fractal) => this.set({ fractal }));
        const slider = (key: keyof typeof this.sliders, label: string, description: string, step: number, digits: number) =>
            addSlider(knobs, { label, description, ...SCHEMA[key], step, value: this.state[key], format: formatFixed(digits), onInput: (v) => this.set({ [key]: v }) });
        this.sliders = {
            power: slider('power', 'power', 'the power n of z ↦ zⁿ + c', 0.25, 2),
            bulbIterations: slider('bulbIterations', 'iterations', 'iterations of the Mandelbulb formula', 1, 0),
            spongeIterations: slider('spongeIterations', 'iterations', 'folds of the Menger sponge', 1, 0),
            lipschitz: slider('lipschitz', 'MAP_LIPSCHITZ', 'step factor: each step is f divided by it', 0.25, 2),
            distance: slider('distance', 'camera distance', 'distance of the camera from the centre', 0.05, 2),
        };
        this.toggles = {
            bounding: addToggle(knobs, 'bounding volume', this.state.bounding, (bounding) => this.set({ bounding })),
            stepCost: addToggle(knobs, 'step-cost view', this.state.stepCost, (stepCost) => this.set({ stepCost })),
        };
        this.legend = new CostLegend(knobs);
        this.label = addReadout(knobs, 'the field and its label');
        this.cost = addReadout(knobs, 'evaluations of the field per pixel, counted on the GPU');
        this.cost.setAttribute('aria-live', 'polite');
        this.parts.canvas.setAttribute('aria-label', `${this.parts.canvas.getAttribute('aria-label')}: drag to turn the camera, or use the arrow keys; + and − move it nearer and farther`);
        addOrbitDrag(this.parts.canvas, () => this.orbit, (orbit) => this.set(orbit));
        this.stateChanged();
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

    protected override setup(): void {
        this.showCount();
    }

    protected override stateChanged(): void {
        const menger = this.state.fractal === 'menger';
        this.choice.set(this.state.fractal);
        for (const [key, slider] of Object.entries(this.sliders)) {
            slider.set(this.state[key as keyof typeof this.sliders]);
            const bulbOnly = key === 'power' || key === 'bulbIterations' || key === 'lipschitz';
            slider.input.parentElement!.hidden = key === 'spongeIterations' ? !menger : bulbOnly && menger;
        }
        this.toggles.bounding.checked = this.state.bounding;
        this.toggles.stepCost.checked = this.state.stepCost;
        this.legend.show(this.state.stepCost, FRACTALS.march.maxSteps);
        // The lit picture needs no key; the step-cost view does.
        this.legend.root.hidden = !this.state.stepCost;
        this.label.textContent = menger
            ? 'f = the cube’s distance after the folds, ÷ 3 per fold · a bound, L = 1: each step is f'
            : `f = 0.5·log(r)·r/dr · not a bound (|∇f| up to ${MANDELBULB_LIPSCHITZ} just outside): each step is f / ${this.state.lipschitz.toFixed(2)}`;
    }

    /** Every change the reader makes draws coarse frames until the knobs rest. */
    override set(patch: Parameters<GLWidget<typeof SCHEMA>['set']>[0]): void {
        super.set(patch);
        this.settle.moved();
    }

    protected override resolutionScale(): number {
        return this.settle.scale;
    }

    protected programSpec(): ProgramSpec {
        return {
            scene,
            defines: {
                MAP_LIPSCHITZ: glslFloat(lipschitzOf(this.view)),
                ...marchDefines(FRACTALS.march),
                FRACTAL_MENGER: this.state.fractal === 'menger',
                BOUNDING_VOLUME: this.state.bounding,
                STEP_COST_VIEW: this.state.stepCost,
            },
        };
    }

    protected draw(gl: WebGL2RenderingContext, program: Program, target: Target): void {
        setUniforms(gl, program, {
            u_resolution: [target.width, target.height],
            u_eye: orbitEye(this.orbit),
            u_power: this.state.power,
            u_iterations: this.view.iterations,
        });
        gl.drawArrays(gl.TRIANGLES, 0, 3);
        // Only a frame on the canvas (the default framebuffer) counts as one the reader saw.
        if (gl.getParameter(gl.FRAMEBUFFER_BINDING) === null) this.settle.drew();
    }

    protected override drawFallback(context: CanvasRenderingContext2D, width: number, height: number): void {
        const view = this.view;
        paintCoarse(context, width, height, FALLBACK_PIXELS, (fragCoord, resolution) => fractalColor(view, this.orbit, screenUv(fragCoord, resolution)));
    }

    /** The knobs rested: count again (the count's render asks for the full-resolution frame). */
    private rest(): void {
        this.showCount();
        this.invalidate();
    }

    private showCount(): void {
        if (!this.gl || this.gl.isContextLost()) return;
        const { evaluations, outOfSteps } = this.countEvaluations();
        this.cost.textContent = `${evaluations.toFixed(1)} evaluations of the field per pixel (counted on the GPU)` +
            (outOfSteps > 0 ? `; ${(100 * outOfSteps).toFixed(1)} % of pixels out of steps` : '');
    }
}
