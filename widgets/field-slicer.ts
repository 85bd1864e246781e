// widgets/field-slicer.ts — Level 3, "Same formulas, three components": a movable plane cuts the
// 3D field length(p) − 0.7, and the slice is painted as a Level-1 distance picture.
import { GLWidget, type ProgramSpec, type Target } from '../lib/widget.ts';
import { type Program, setUniforms } from '../lib/gl/program.ts';
import { SLICER, sliceRadius, slicerStillColor } from '../lib/scenes/field-slicer.ts';
import scene from '../shaders/scenes/field-slicer.frag';
import type { Schema } from '../lib/state.ts';
import { marchDefines } from './parts/march-knobs.ts';
import { paintPixels } from './parts/fallback.ts';
import { type Slider, addReadout, addSlider, formatFixed } from './parts/knobs.ts';

const SCHEMA = {
    sliceZ: { kind: 'number', min: SLICER.sliceZRange[0], max: SLICER.sliceZRange[1], default: 0.3 },
} satisfies Schema;

export default class FieldSlicer extends GLWidget<typeof SCHEMA> {
    private readonly slider: Slider;
    private readonly readout: HTMLOutputElement;

    constructor(figure: HTMLElement) {
        super(figure, SCHEMA);
        this.slider = addSlider(this.parts.knobs, {
            label: 'plane z',
            description: 'height of the slicing plane along z',
            ...SCHEMA.sliceZ,
            step: 0.01,
            value: this.state.sliceZ,
            format: formatFixed(2),
            onInput: (sliceZ) => this.set({ sliceZ }),
        });
        this.readout = addReadout(this.parts.knobs, 'what the slice holds');
        this.stateChanged();
    }

    protected override stateChanged(): void {
        this.slider.set(this.state.sliceZ);
        const radius = sliceRadius(this.state.sliceZ);
        this.readout.textContent = radius === null
            ? 'slice: empty — the plane has passed the pole'
            : `slice: a circle of radius ${radius.toFixed(3)}`;
    }

    protected programSpec(): ProgramSpec {
        return { scene, defines: marchDefines(SLICER.march) };
    }

    protected draw(gl: WebGL2RenderingContext, program: Program, target: Target): void {
        setUniforms(gl, program, { u_resolution: [target.width, target.height], u_sliceZ: this.state.sliceZ });
        gl.drawArrays(gl.TRIANGLES, 0, 3);
    }

    protected override drawFallback(context: CanvasRenderingContext2D, width: number, height: number): void {
        paintPixels(context, width, height, (fragCoord) => slicerStillColor(fragCoord, [width, height], this.state.sliceZ));
    }
}
