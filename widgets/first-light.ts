// widgets/first-light.ts — Level 3, showpiece B: the stepper's scene in 3D, one march per pixel
// from a camera standing where the stepper's ray starts and looking along it. A click (or the
// keyboard) picks a pixel, whose ray the stepper then shows.
import { FullscreenWidget } from './base/fullscreen-widget.ts';
import { FIRST_LIGHT_SCHEMA, cameraRay, firstLightField, screenUv } from '../lib/scenes/first-light.ts';
import { raymarch } from '../lib/march.ts';
import { MARCH_KEYS, marchDefines, marchOptionsOf } from '../lib/march-knobs.ts';
import { viridis } from '../lib/color.ts';
import type { Vec2 } from '../lib/vec.ts';
import scene from '../shaders/scenes/first-light.frag';
import { type SharedRay, knobsOf, linkSets, sharedRayOf, viewOf } from './parts/shared-ray.ts';
import { fieldDefines } from '../lib/scenes/blob.ts';
import { CostLegend } from './parts/cost-legend.ts';
import { element, showText } from './parts/figure.ts';
import { SHIFT_FACTOR, arrowDirection, pointerOffset } from './parts/input.ts';

const PICK_STEP = 0.02; // screen units per arrow key press

export default class FirstLight extends FullscreenWidget<typeof FIRST_LIGHT_SCHEMA> {
    private readonly shared: SharedRay;
    private readonly legend: CostLegend;
    private readonly cameraNote = element('p', 'first-light-camera');

    constructor(figure: HTMLElement) {
        super(figure, scene, FIRST_LIGHT_SCHEMA);
        this.shared = sharedRayOf(document);
        this.state = { ...this.state, ...this.shared.joinKnobs(knobsOf(this.state), linkSets(figure, FIRST_LIGHT_SCHEMA, 'knobs'), 'first-light') };
        const switches = element('div', 'first-light-switches');
        this.parts.knobs.append(switches);
        this.bindToggle('stepCost', switches);
        this.bindChoice('field', switches, 'select');
        for (const key of MARCH_KEYS) this.bindSlider(key);
        this.legend = new CostLegend(this.parts.knobs);
        this.parts.knobs.append(this.cameraNote);
        const canvas = this.parts.canvas;
        canvas.tabIndex = 0;
        canvas.setAttribute('aria-label', 'First light: click a pixel, or use the arrow keys, to show its ray in the stepper');
        canvas.addEventListener('click', (event) => this.pickAt(event));
        canvas.addEventListener('keydown', (event) => this.keyDown(event));
        this.shared.subscribe(({ source, what }) => {
            if (what === 'knobs') return source === 'first-light' ? undefined : this.set(this.shared.knobs ?? {});
            this.state = { ...this.state, ...this.shared.view };
            this.showCamera();
            this.invalidate();
        });
        this.state = { ...this.state, ...this.shared.joinView(viewOf(this.state), linkSets(figure, FIRST_LIGHT_SCHEMA, 'view'), 'first-light') };
        this.showCamera();
    }

    /** Picks the pixel whose centre is fragCoord on a drawing buffer of this size (tests use it too). */
    pickPixel(fragCoord: Vec2, resolution: Vec2): void {
        this.shared.pickPixel(screenUv(fragCoord, resolution));
    }

    protected override stateChanged(): void {
        this.shared.setKnobs(knobsOf(this.state), 'first-light');
    }

    protected override showReadouts(): void {
        this.legend.show(this.state.stepCost, this.state.maxSteps);
    }

    protected override defines() {
        return {
            ...marchDefines(marchOptionsOf(this.state)),
            STEP_COST_VIEW: this.state.stepCost,
            ...fieldDefines(this.state.field),
        };
    }

    protected uniforms() {
        const camera = this.shared.camera;
        return { u_eye: camera.eye, u_forward: camera.forward, u_picked: this.shared.pickedPixel?.uv ?? [0, 0] };
    }

    /** Without WebGL2: the twin's step-cost view, a still that holds both the silhouette and the cost of each ray. */
    protected override stillColor(fragCoord: Vec2, resolution: Vec2) {
        const options = marchOptionsOf(this.state);
        const camera = this.shared.camera;
        return viridis(raymarch(firstLightField(this.state.field), camera.eye, cameraRay(camera, screenUv(fragCoord, resolution)), options).steps / options.maxSteps);
    }

    private pickAt(event: MouseEvent): void {
        const canvas = this.parts.canvas;
        const { offset, size } = pointerOffset(canvas, event);
        const x = Math.floor((offset[0] / size[0]) * canvas.width);
        const y = Math.floor((offset[1] / size[1]) * canvas.height);
        this.pickPixel([x + 0.5, canvas.height - y - 0.5], [canvas.width, canvas.height]);
    }

    private keyDown(event: KeyboardEvent): void {
        const move = arrowDirection(event);
        if (!move) return;
        event.preventDefault();
        const [u, v] = this.shared.pickedPixel?.uv ?? [0, 0];
        const step = event.shiftKey ? SHIFT_FACTOR * PICK_STEP : PICK_STEP;
        this.shared.pickPixel([u + move[0] * step, v + move[1] * step]);
    }

    private showCamera(): void {
        const { eye, forward } = this.shared.camera;
        const format = (v: readonly number[]) => `(${v.map((x) => x.toFixed(2).replace(/^-(0\.00)$/, '$1')).join(', ')})`;
        const picked = this.shared.pickedPixel;
        showText(this.cameraNote, `Camera at ${format(eye)}, looking along ${format(forward)}.` +
            (picked ? ' The ringed pixel’s ray is in the stepper.' : ' The ringed centre pixel’s ray is the stepper’s.'));
    }
}
