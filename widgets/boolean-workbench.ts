// widgets/boolean-workbench.ts — Level 2, "Union, intersection, subtraction": drag a circle and a box,
// pick how to combine them, and read what the result's field honestly is.
import { GLWidget, type ProgramSpec, type Target } from '../lib/widget.ts';
import { type Program, setUniforms } from '../lib/gl/program.ts';
import { BOOLEAN_OPS, type BooleanOp, OPERATIONS, WORKBENCH, workbenchStillColor } from '../lib/scenes/boolean-workbench.ts';
import { paintPixels } from './parts/fallback.ts';
import scene from '../shaders/scenes/boolean-workbench.frag';
import type { Schema } from '../lib/state.ts';
import type { Vec2 } from '../lib/vec.ts';
import { addReadout, formatFixed } from './parts/knobs.ts';
import { type Choice, addChoice } from './parts/choice.ts';
import { DragPoints } from './parts/drag-points.ts';

const { x, y } = WORKBENCH.centreRange;
const SCHEMA = {
    op: { kind: 'choice', options: BOOLEAN_OPS, default: 'union' as BooleanOp },
    ax: { kind: 'number', min: x[0], max: x[1], default: -0.35 },
    ay: { kind: 'number', min: y[0], max: y[1], default: 0.1 },
    bx: { kind: 'number', min: x[0], max: x[1], default: 0.3 },
    by: { kind: 'number', min: y[0], max: y[1], default: -0.1 },
} satisfies Schema;

const fixed2 = formatFixed(2);

export default class BooleanWorkbench extends GLWidget<typeof SCHEMA> {
    private readonly opChoice: Choice<BooleanOp>;
    private readonly result: HTMLOutputElement;
    private readonly honesty: HTMLOutputElement;
    private readonly drag: DragPoints;

    constructor(figure: HTMLElement) {
        super(figure, SCHEMA);
        this.opChoice = addChoice(this.parts.knobs, 'combine', BOOLEAN_OPS.map((value) => ({ value, label: `${value} ${OPERATIONS[value].formula}` })), this.state.op, (op) => this.set({ op }));
        this.result = addReadout(this.parts.knobs, 'the result and where its shapes stand');
        this.honesty = addReadout(this.parts.knobs, 'what kind of field the result is');
        this.drag = new DragPoints(this.parts.canvas, {
            halfHeight: WORKBENCH.halfHeight,
            keyStep: 0.02,
            points: [
                { name: 'the circle a', get: () => this.circleCentre, set: ([ax, ay]) => this.set({ ax, ay }) },
                { name: 'the box b', get: () => this.boxCentre, set: ([bx, by]) => this.set({ bx, by }) },
            ],
            onSelectionChange: () => this.invalidate(),
        });
        this.stateChanged();
    }

    private get circleCentre(): Vec2 {
        return [this.state.ax, this.state.ay];
    }

    private get boxCentre(): Vec2 {
        return [this.state.bx, this.state.by];
    }

    protected override stateChanged(): void {
        this.opChoice.set(this.state.op);
        const op = OPERATIONS[this.state.op];
        this.result.textContent = `${op.call} = ${op.formula} · circle a at (${fixed2(this.state.ax)}, ${fixed2(this.state.ay)}) · box b at (${fixed2(this.state.bx)}, ${fixed2(this.state.by)})`;
        this.honesty.textContent = `${op.label.kind}, L = ${op.label.lipschitz}: ${op.exactWhere}`;
    }

    protected programSpec(): ProgramSpec {
        return { scene, defines: {} };
    }

    protected draw(gl: WebGL2RenderingContext, program: Program, target: Target): void {
        setUniforms(gl, program, {
            u_resolution: [target.width, target.height],
            u_op: BOOLEAN_OPS.indexOf(this.state.op),
            u_circleCentre: this.circleCentre,
            u_boxCentre: this.boxCentre,
            u_ringed: this.drag.ringed,
        });
        gl.drawArrays(gl.TRIANGLES, 0, 3);
    }

    protected override drawFallback(context: CanvasRenderingContext2D, width: number, height: number): void {
        paintPixels(context, width, height, (fragCoord) => workbenchStillColor(fragCoord, [width, height], this.state.op, this.circleCentre, this.boxCentre));
    }
}
