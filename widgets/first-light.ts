// widgets/first-light.ts — Level 3, showpiece B: the stepper's scene in 3D, one march per pixel
// from a camera standing where the stepper's ray starts and looking along it. A click (or the
// keyboard) picks a pixel, whose ray the stepper then shows.
import { GLWidget, type ProgramSpec, type Target } from '../lib/widget.ts';
import { type Program, setUniforms } from '../lib/gl/program.ts';
import { type FieldMode, cameraRay, firstLightField, screenUv } from '../lib/scenes/first-light.ts';
import { raymarch } from '../lib/march.ts';
import { viridis } from '../lib/color.ts';
import { paintPixels } from './parts/fallback.ts';
import type { Schema } from '../lib/state.ts';
import type { Vec2 } from '../lib/vec.ts';
import scene from '../shaders/scenes/first-light.frag';
import { addToggle } from './parts/knobs.ts';
import { marchDefines } from './parts/march-knobs.ts';
import { MARCH_SCHEMA, type MarchSliders, addMarchSliders, marchOptionsOf } from './parts/march-sliders.ts';
import { type SharedRay, sharedRayOf } from './parts/shared-ray.ts';
import { CostLegend } from './parts/cost-legend.ts';
import { element } from './parts/figure.ts';

const FIELDS: readonly FieldMode[] = ['true', 'overestimate', 'timid'];
const SCHEMA = {
    stepCost: { kind: 'boolean', default: false },
    field: { kind: 'choice', options: FIELDS, default: 'true' as FieldMode },
    ...MARCH_SCHEMA,
} satisfies Schema;

const FIELD_LABELS: Record<FieldMode, string> = {
    true: 'the true field (L = 1)',
    overestimate: 'overestimating: 1.8 × the field',
    timid: 'timid bound: 0.1 × the field',
};
const PICK_STEP = 0.02; // screen units per arrow key press

export default class FirstLight extends GLWidget<typeof SCHEMA> {
    private readonly shared: SharedRay;
    private readonly costToggle: HTMLInputElement;
    private readonly fieldChoice: HTMLSelectElement;
    private readonly sliders: MarchSliders;
    private readonly legend: CostLegend;
    private readonly cameraNote = element('p', 'first-light-camera');

    constructor(figure: HTMLElement) {
        super(figure, SCHEMA);
        this.shared = sharedRayOf(document);
        const switches = element('div', 'first-light-switches');
        this.parts.knobs.append(switches);
        this.costToggle = addToggle(switches, 'step-cost view', this.state.stepCost, (stepCost) => this.set({ stepCost }));
        this.fieldChoice = this.addFieldChoice(switches);
        this.sliders = addMarchSliders(this.parts.knobs, this.state, (patch) => this.set(patch));
        this.legend = new CostLegend(this.parts.knobs);
        this.parts.knobs.append(this.cameraNote);
        const canvas = this.parts.canvas;
        canvas.tabIndex = 0;
        canvas.setAttribute('aria-label', 'First light: click a pixel, or use the arrow keys, to show its ray in the stepper');
        canvas.addEventListener('click', (event) => this.pickAt(event));
        canvas.addEventListener('keydown', (event) => this.keyDown(event));
        this.shared.subscribe(() => {
            this.showCamera();
            this.invalidate();
        });
        this.stateChanged();
        this.showCamera();
    }

    /** Picks the pixel whose centre is fragCoord on a drawing buffer of this size (tests use it too). */
    pickPixel(fragCoord: Vec2, resolution: Vec2): void {
        this.shared.pickPixel(screenUv(fragCoord, resolution));
    }

    protected override stateChanged(): void {
        this.costToggle.checked = this.state.stepCost;
        this.fieldChoice.value = this.state.field;
        this.sliders.show(this.state);
        this.legend.show(this.state.stepCost, this.state.maxSteps);
    }

    protected programSpec(): ProgramSpec {
        return {
            scene,
            defines: {
                ...marchDefines(marchOptionsOf(this.state)),
                STEP_COST_VIEW: this.state.stepCost,
                FIELD_OVERESTIMATE: this.state.field === 'overestimate',
                FIELD_TIMID: this.state.field === 'timid',
            },
        };
    }

    protected draw(gl: WebGL2RenderingContext, program: Program, target: Target): void {
        const camera = this.shared.camera;
        const picked = this.shared.pickedPixel;
        setUniforms(gl, program, {
            u_resolution: [target.width, target.height],
            u_eye: camera.eye,
            u_forward: camera.forward,
            u_picked: picked?.uv ?? [0, 0],
        });
        gl.drawArrays(gl.TRIANGLES, 0, 3);
    }

    /** Without WebGL2: the twin's step-cost view, a still that holds both the silhouette and the cost of each ray. */
    protected override drawFallback(context: CanvasRenderingContext2D, width: number, height: number): void {
        const camera = this.shared.camera;
        const map = firstLightField(this.state.field);
        const options = marchOptionsOf(this.state);
        paintPixels(context, width, height, (fragCoord) =>
            viridis(raymarch(map, camera.eye, cameraRay(camera, screenUv(fragCoord, [width, height])), options).steps / options.maxSteps));
    }

    private addFieldChoice(container: HTMLElement): HTMLSelectElement {
        const label = element('label', 'knob knob-select-row');
        const select = element('select', 'knob-select');
        for (const field of FIELDS) select.append(new Option(FIELD_LABELS[field], field));
        select.addEventListener('change', () => this.set({ field: select.value }));
        label.append(element('span', 'knob-label', 'field'), select);
        container.append(label);
        return select;
    }

    private pickAt(event: MouseEvent): void {
        const canvas = this.parts.canvas;
        const box = canvas.getBoundingClientRect();
        const x = Math.floor(((event.clientX - box.left) / box.width) * canvas.width);
        const y = Math.floor(((event.clientY - box.top) / box.height) * canvas.height);
        this.pickPixel([x + 0.5, canvas.height - y - 0.5], [canvas.width, canvas.height]);
    }

    private keyDown(event: KeyboardEvent): void {
        const move = ({ ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] } as Record<string, Vec2>)[event.key];
        if (!move) return;
        event.preventDefault();
        const [u, v] = this.shared.pickedPixel?.uv ?? [0, 0];
        const step = event.shiftKey ? 5 * PICK_STEP : PICK_STEP;
        this.shared.pickPixel([u + move[0] * step, v + move[1] * step]);
    }

    private showCamera(): void {
        const { eye, forward } = this.shared.camera;
        const format = (v: readonly number[]) => `(${v.map((x) => x.toFixed(2).replace(/^-(0\.00)$/, '$1')).join(', ')})`;
        const picked = this.shared.pickedPixel;
        this.cameraNote.textContent = `Camera at ${format(eye)}, looking along ${format(forward)}.` +
            (picked ? ' The ringed pixel’s ray is in the stepper.' : ' The ringed centre pixel’s ray is the stepper’s.');
    }
}
