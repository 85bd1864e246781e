// widgets/sphere-stepper.ts — Level 3, showpiece A: the reader aims a ray across a slice of the
// blob and watches sphere tracing leap from safety circle to safety circle. The picture is the
// GPU's; the circles and points come from the float64 twin, whose end point the GPU's must match.
import { FullscreenWidget } from './base/fullscreen-widget.ts';
import { type MarchOptions, type MarchResult, raymarch } from '../lib/march.ts';
import { MARCH_KEYS, marchDefines, marchOptionsOf } from '../lib/march-knobs.ts';
import { fieldDefines, firstLightField, planeTilt, sliceField } from '../lib/scenes/blob.ts';
import { MIN_GRADIENT, STEPPER_SCHEMA, type PlaneRay, rayDirection2, stepperPixelSize, stepperPoint } from '../lib/scenes/sphere-stepper.ts';
import { gradientLength2 } from '../lib/analysis.ts';
import { distanceColor } from '../lib/color.ts';
import type { Vec2 } from '../lib/vec.ts';
import scene from '../shaders/scenes/sphere-stepper.frag';
import { addButton } from './parts/knobs.ts';
import { type SharedRay, knobsOf, linkSets, sharedRayOf, viewOf } from './parts/shared-ray.ts';
import { StepperOverlay, type Visit } from './parts/stepper-overlay.ts';
import { ConvergencePlot } from './parts/convergence-plot.ts';
import { element, showText } from './parts/figure.ts';

const STEP_INTERVAL_MS = 300;

export type StepperMarch = { result: MarchResult; visits: Visit[] };

export default class SphereStepper extends FullscreenWidget<typeof STEPPER_SCHEMA> {
    private readonly shared: SharedRay;
    private readonly overlay: StepperOverlay;
    private readonly counter = element('output', 'readout stepper-counter');
    private readonly status = element('p', 'stepper-status');
    private readonly planeNote = element('p', 'stepper-plane');
    private readonly levelButton: HTMLButtonElement;
    private readonly playButton: HTMLButtonElement;
    private readonly plot: ConvergencePlot | null;
    private marched: StepperMarch = { result: { t: 0, steps: 0, status: 'miss' }, visits: [] };
    private shown = 0;
    private playing = false;
    private lastStepAt = 0;
    private applyingShared = false;

    constructor(figure: HTMLElement) {
        super(figure, scene, STEPPER_SCHEMA);
        this.shared = sharedRayOf(document);
        this.state = { ...this.state, ...this.shared.joinKnobs(knobsOf(this.state), linkSets(figure, STEPPER_SCHEMA, 'knobs'), 'stepper') };
        this.overlay = new StepperOverlay(this.parts.stage, {
            ray: () => this.planeRay,
            onRay: (ray) => this.set({ originX: ray.origin[0], originY: ray.origin[1], angle: ray.angle }),
        });
        const controls = element('div', 'stepper-controls');
        addButton(controls, 'Step', () => this.step());
        this.playButton = addButton(controls, 'Play', () => this.togglePlay());
        addButton(controls, 'Reset', () => this.resetMarch());
        this.levelButton = addButton(controls, 'Level the slice', () => this.shared.levelPlane(this.planeRay));
        this.counter.setAttribute('aria-label', 'steps taken');
        this.status.setAttribute('aria-live', 'polite');
        controls.append(this.counter, this.status);
        this.parts.knobs.append(controls);
        this.bindChoice('field', this.parts.knobs, 'select');
        for (const key of MARCH_KEYS) this.bindSlider(key);
        this.parts.knobs.append(this.planeNote);
        const plotHost = document.querySelector<HTMLElement>('[data-plot="sphere-stepper-convergence"]');
        this.plot = plotHost ? new ConvergencePlot(plotHost) : null;
        this.shared.subscribe(({ source, what }) => {
            if (what === 'knobs') return source === 'stepper' ? undefined : this.set(this.shared.knobs ?? {});
            if (source === 'stepper') return this.set(this.shared.view); // the ray as the shared plane holds it, marched
            this.applyingShared = true;
            this.set(this.shared.view);
            this.applyingShared = false;
        });
        // Joining second (first light built first, as a link to it makes it), the stepper takes the
        // page's view; left at its own defaults, its first frame would move the shared ray back to them.
        this.state = { ...this.state, ...this.shared.joinView(viewOf(this.state), linkSets(figure, STEPPER_SCHEMA, 'view'), 'stepper') };
    }

    /** The twin's march of the current ray, visit by visit (tests read it). */
    get march(): StepperMarch {
        return this.marched;
    }

    get marchOptions(): MarchOptions {
        return marchOptionsOf(this.state);
    }

    private get planeRay(): PlaneRay {
        return { origin: [this.state.originX, this.state.originY], angle: this.state.angle };
    }

    protected override stateChanged(): void {
        this.shared.setKnobs(knobsOf(this.state), 'stepper');
        const ray = this.planeRay;
        const sharedRay = this.shared.ray;
        if (!this.applyingShared && (ray.origin[0] !== sharedRay.origin[0] || ray.origin[1] !== sharedRay.origin[1] || ray.angle !== sharedRay.angle)) {
            this.shared.moveRay(ray); // notifies back, and lands in the branch below
            return;
        }
        const visits: Visit[] = [];
        const field = this.field;
        const result = raymarch(field, ray.origin, rayDirection2(ray.angle), this.marchOptions, (t, d) => visits.push({ t, d }));
        this.marched = { result, visits };
        this.shown = visits.length;
        this.playing = false;
    }

    /** The convergence plot, the slice's note and the march's progress: after the frame's draw call, while the GPU draws. */
    protected override showReadouts(): void {
        const ray = this.planeRay;
        const { result, visits } = this.marched;
        this.plot?.showRay({ map: this.field, ro: ray.origin, rd: rayDirection2(ray.angle), options: this.marchOptions, visits, result });
        const tilt = planeTilt(this.shared.plane);
        this.levelButton.hidden = tilt < 1e-9;
        showText(this.planeNote, tilt < 1e-9
            ? 'Slice: the camera’s horizontal plane, y = 0.2, seen from above.'
            : `Slice: the plane through the pixel you picked in first light and the camera’s right vector, tilted ${(tilt * 180 / Math.PI).toFixed(1)}° from the horizontal. Levelling it keeps the ray as drawn here, so first light’s camera turns to look along it.`);
        this.showProgress();
    }

    /** The field on the slice, switched as first light's is. */
    private get field(): (q: Vec2) => number {
        return sliceField(this.shared.plane, firstLightField(this.state.field));
    }

    protected override defines() {
        return { ...marchDefines(this.marchOptions), ...fieldDefines(this.state.field) };
    }

    protected override animating(): boolean {
        return this.playing;
    }

    protected uniforms() {
        if (this.playing && performance.now() - this.lastStepAt >= STEP_INTERVAL_MS) this.advance();
        const plane = this.shared.plane;
        return {
            u_planeOrigin: plane.origin, u_planeX: plane.axisX, u_planeY: plane.axisY,
            u_rayOrigin: [this.state.originX, this.state.originY], u_rayDir: rayDirection2(this.state.angle),
            u_showEnd: this.shown >= this.marched.visits.length ? 1 : 0,
        };
    }

    /** Without WebGL2: the slice's distance picture from the twin, with the drawing layer over it as usual. */
    protected override stillColor(fragCoord: Vec2, resolution: Vec2) {
        const q = stepperPoint(fragCoord, resolution);
        const pixel = stepperPixelSize(resolution);
        return distanceColor(this.field(q), pixel * Math.max(gradientLength2(this.field, q, pixel), MIN_GRADIENT));
    }

    protected override drawOverlay(): void {
        this.overlay.draw(this.planeRay, this.marched.visits, this.shown);
    }

    private step(): void {
        this.playing = false;
        if (this.shown >= this.marched.visits.length) this.shown = 0;
        this.shown++;
        this.showProgress();
        this.invalidate();
    }

    private togglePlay(): void {
        if (this.playing) {
            this.playing = false;
        } else if (matchMedia('(prefers-reduced-motion: reduce)').matches) {
            this.shown = this.marched.visits.length;
        } else {
            if (this.shown >= this.marched.visits.length) this.shown = 0;
            this.playing = true;
            this.lastStepAt = performance.now() - STEP_INTERVAL_MS;
        }
        this.showProgress();
        this.invalidate();
    }

    private resetMarch(): void {
        this.playing = false;
        this.shown = 0;
        this.showProgress();
        this.invalidate();
    }

    private advance(): void {
        this.shown = Math.min(this.shown + 1, this.marched.visits.length);
        this.lastStepAt = performance.now();
        if (this.shown >= this.marched.visits.length) this.playing = false;
        this.showProgress();
    }

    private showProgress(): void {
        const { result, visits } = this.marched;
        showText(this.counter, `steps = ${this.shown}`);
        showText(this.playButton, this.playing ? 'Pause' : 'Play');
        const far = this.marchOptions.far;
        showText(this.status, this.shown === 0 && visits.length > 0 ? 'ready: press Step or Play'
            : this.shown < visits.length ? 'marching…'
            : result.status === 'hit' ? `hit at t = ${result.t.toFixed(3)}`
            : result.status === 'miss' ? `miss: t = ${result.t.toFixed(2)} passed the far limit ${far.toFixed(1)}`
            : `out of steps: all MAX_STEPS = ${this.marchOptions.maxSteps} used, stopped at t = ${result.t.toFixed(3)}`);
    }
}
