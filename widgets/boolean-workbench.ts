// widgets/boolean-workbench.ts — Level 2, "Union, intersection, subtraction": drag a circle and a box,
// pick how to combine them, and read what the result's field honestly is.
import { FullscreenWidget } from './base/fullscreen-widget.ts';
import { BOOLEAN_OPS, OPERATIONS, WORKBENCH, WORKBENCH_SCHEMA, shapesOverlap, workbenchStillColor } from '../lib/scenes/boolean-workbench.ts';
import { formatFixed } from '../lib/format.ts';
import type { Vec2 } from '../lib/vec.ts';
import scene from '../shaders/scenes/boolean-workbench.frag';
import { addReadout } from './parts/knobs.ts';
import type { DragPoints } from './parts/drag-points.ts';
import { showText } from './parts/figure.ts';

const fixed2 = formatFixed(2);

export default class BooleanWorkbench extends FullscreenWidget<typeof WORKBENCH_SCHEMA> {
    private readonly result: HTMLOutputElement;
    private readonly honesty: HTMLOutputElement;
    private readonly drag: DragPoints;

    constructor(figure: HTMLElement) {
        super(figure, scene, WORKBENCH_SCHEMA);
        this.bindChoice('op');
        this.result = addReadout(this.parts.knobs, 'the result and where its shapes stand');
        this.honesty = addReadout(this.parts.knobs, 'what kind of field the result is');
        this.drag = this.addDragPoints(WORKBENCH.halfHeight, [
            { name: 'the circle a', get: () => this.circleCentre, set: ([ax, ay]) => this.set({ ax, ay }) },
            { name: 'the box b', get: () => this.boxCentre, set: ([bx, by]) => this.set({ bx, by }) },
        ]);
    }

    private get circleCentre(): Vec2 {
        return [this.state.ax, this.state.ay];
    }

    private get boxCentre(): Vec2 {
        return [this.state.bx, this.state.by];
    }

    protected override showReadouts(): void {
        const op = OPERATIONS[this.state.op];
        showText(this.result, `${op.call} = ${op.formula} · circle a at (${fixed2(this.state.ax)}, ${fixed2(this.state.ay)}) · box b at (${fixed2(this.state.bx)}, ${fixed2(this.state.by)})`);
        const where = shapesOverlap(this.circleCentre, this.boxCentre) ? op.exactWhere.overlapping : op.exactWhere.apart;
        showText(this.honesty, `${op.label.kind}, L = ${op.label.lipschitz}: ${where}`);
    }

    protected uniforms() {
        return { u_op: BOOLEAN_OPS.indexOf(this.state.op), u_circleCentre: this.circleCentre, u_boxCentre: this.boxCentre, u_ringed: this.drag.ringed };
    }

    protected override stillColor(fragCoord: Vec2, resolution: Vec2) {
        return workbenchStillColor(fragCoord, resolution, this.state.op, this.circleCentre, this.boxCentre);
    }
}
