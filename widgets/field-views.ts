// widgets/field-views.ts — Level 1, "Many pictures of one field": a choice of shapes, each painted
// in sign colours, contour stripes or a grey ramp, with the shape's label from the library registry.
import { FullscreenWidget } from './base/fullscreen-widget.ts';
import { FIELD_VIEWS_SCHEMA, type PaintName, SHAPES, SHAPE_FIELDS, fieldViewsStillColor } from '../lib/scenes/field-views.ts';
import type { Vec2 } from '../lib/vec.ts';
import scene from '../shaders/scenes/field-views.frag';
import { addReadout } from './parts/knobs.ts';
import { showText } from './parts/figure.ts';

const PAINT_DEFINES: Record<PaintName, string | null> = { sign: null, stripes: 'PAINT_STRIPES', grey: 'PAINT_GREY' };

export default class FieldViews extends FullscreenWidget<typeof FIELD_VIEWS_SCHEMA> {
    private readonly label: HTMLOutputElement;

    constructor(figure: HTMLElement) {
        super(figure, scene, FIELD_VIEWS_SCHEMA);
        this.bindChoice('shape');
        this.bindChoice('paint');
        this.label = addReadout(this.parts.knobs, 'the field and its label');
    }

    protected override showReadouts(): void {
        const { formula, label } = SHAPE_FIELDS[this.state.shape];
        showText(this.label, `f(p) = ${formula} · ${label.kind}, L = ${label.lipschitz}`);
    }

    protected override defines() {
        const define = PAINT_DEFINES[this.state.paint];
        return define ? { [define]: true } : {};
    }

    protected uniforms() {
        return { u_shape: SHAPES.indexOf(this.state.shape) };
    }

    protected override stillColor(fragCoord: Vec2, resolution: Vec2) {
        return fieldViewsStillColor(fragCoord, resolution, this.state.shape, this.state.paint);
    }
}
