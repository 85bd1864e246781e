// widgets/field-views.ts — Level 1, "Many pictures of one field": a choice of shapes, each painted
// in sign colours, contour stripes or a grey ramp, with the shape's label from the library registry.
import { GLWidget, type ProgramSpec, type Target } from '../lib/widget.ts';
import { type Program, setUniforms } from '../lib/gl/program.ts';
import { PAINTS, type PaintName, SHAPES, SHAPE_FIELDS, type ShapeName, fieldViewsStillColor } from '../lib/scenes/field-views.ts';
import { paintPixels } from './parts/fallback.ts';
import scene from '../shaders/scenes/field-views.frag';
import type { Schema } from '../lib/state.ts';
import { addReadout } from './parts/knobs.ts';
import { type Choice, addChoice } from './parts/choice.ts';

const SCHEMA = {
    shape: { kind: 'choice', options: SHAPES, default: 'box' as ShapeName },
    paint: { kind: 'choice', options: PAINTS, default: 'sign' as PaintName },
} satisfies Schema;

const PAINT_LABELS: Record<PaintName, string> = { sign: 'sign colours', stripes: 'contour stripes', grey: 'grey ramp' };
const PAINT_DEFINES: Record<PaintName, string | null> = { sign: null, stripes: 'PAINT_STRIPES', grey: 'PAINT_GREY' };

export default class FieldViews extends GLWidget<typeof SCHEMA> {
    private readonly shapeChoice: Choice<ShapeName>;
    private readonly paintChoice: Choice<PaintName>;
    private readonly label: HTMLOutputElement;

    constructor(figure: HTMLElement) {
        super(figure, SCHEMA);
        this.shapeChoice = addChoice(this.parts.knobs, 'shape', SHAPES.map((value) => ({ value, label: value })), this.state.shape, (shape) => this.set({ shape }));
        this.paintChoice = addChoice(this.parts.knobs, 'paint', PAINTS.map((value) => ({ value, label: PAINT_LABELS[value] })), this.state.paint, (paint) => this.set({ paint }));
        this.label = addReadout(this.parts.knobs, 'the field and its label');
        this.stateChanged();
    }

    protected override stateChanged(): void {
        this.shapeChoice.set(this.state.shape);
        this.paintChoice.set(this.state.paint);
        const { formula, label } = SHAPE_FIELDS[this.state.shape];
        this.label.textContent = `f(p) = ${formula} · ${label.kind}, L = ${label.lipschitz}`;
    }

    protected programSpec(): ProgramSpec {
        const define = PAINT_DEFINES[this.state.paint];
        return { scene, defines: define ? { [define]: true } : {} };
    }

    protected draw(gl: WebGL2RenderingContext, program: Program, target: Target): void {
        setUniforms(gl, program, { u_resolution: [target.width, target.height], u_shape: SHAPES.indexOf(this.state.shape) });
        gl.drawArrays(gl.TRIANGLES, 0, 3);
    }

    protected override drawFallback(context: CanvasRenderingContext2D, width: number, height: number): void {
        paintPixels(context, width, height, (fragCoord) => fieldViewsStillColor(fragCoord, [width, height], this.state.shape, this.state.paint));
    }
}
