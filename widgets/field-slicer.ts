// widgets/field-slicer.ts — Level 3, "Same formulas, three components": a movable plane cuts the
// 3D field length(p) − 0.7, and the slice is painted as a Level-1 distance picture.
import { FullscreenWidget } from './base/fullscreen-widget.ts';
import { SLICER, SLICER_SCHEMA, sliceRadius, slicerStillColor } from '../lib/scenes/field-slicer.ts';
import { marchDefines } from '../lib/march-knobs.ts';
import type { Vec2 } from '../lib/vec.ts';
import scene from '../shaders/scenes/field-slicer.frag';
import { addReadout } from './parts/knobs.ts';
import { showText } from './parts/figure.ts';

export default class FieldSlicer extends FullscreenWidget<typeof SLICER_SCHEMA> {
    private readonly readout: HTMLOutputElement;

    constructor(figure: HTMLElement) {
        super(figure, scene, SLICER_SCHEMA);
        this.bindSlider('sliceZ');
        this.readout = addReadout(this.parts.knobs, 'what the slice holds');
    }

    protected override showReadouts(): void {
        const radius = sliceRadius(this.state.sliceZ);
        // At the pole the circle has shrunk to the one point the picture still draws as a dot.
        if (radius === null) showText(this.readout, 'slice: empty — the plane has passed the pole');
        else if (radius.toFixed(3) === '0.000') showText(this.readout, 'slice: a single point — the plane touches the pole');
        else showText(this.readout, `slice: a circle of radius ${radius.toFixed(3)}`);
    }

    protected override defines() {
        return marchDefines(SLICER.march);
    }

    protected uniforms() {
        return { u_sliceZ: this.state.sliceZ };
    }

    protected override stillColor(fragCoord: Vec2, resolution: Vec2) {
        return slicerStillColor(fragCoord, resolution, this.state.sliceZ);
    }
}
