// The base of a widget whose picture is one fullscreen pass of its scene: the widget gives the
// scene, its uniforms for a target, its defines for the state and the twin's colour for the
// no-WebGL2 still; the base sets u_resolution, draws, and paints the still. Extra layers over
// the picture (the stepper's overlay) draw in drawOverlay(), after the pass and after the still.
import type { Rgb } from '../../lib/color.ts';
import type { Defines } from '../../lib/glsl/compose.ts';
import type { LinkedShader } from '../../lib/glsl/link.ts';
import { type Program, type UniformValue, setUniforms } from '../../lib/gl/program.ts';
import type { Schema } from '../../lib/state.ts';
import type { Vec2 } from '../../lib/vec.ts';
import { GLWidget, type ProgramSpec, type Target } from './gl-widget.ts';
import { paintStill } from './still.ts';
import { type DragPoint, DragPoints } from '../parts/drag-points.ts';

export type Uniforms = Record<string, UniformValue>;

export abstract class FullscreenWidget<S extends Schema> extends GLWidget<S> {
    constructor(figure: HTMLElement, private readonly scene: LinkedShader, schema: S) {
        super(figure, schema);
    }

    /** The scene's uniforms for this target, besides u_resolution (which the base sets). */
    protected abstract uniforms(target: Target): Uniforms;

    /** The defines the state switches on (optional views, march knobs); none by default. */
    protected defines(): Defines {
        return {};
    }

    /** The twin's colour of the pixel centred at fragCoord (GL convention, y up): the still without WebGL2. */
    protected stillColor?(fragCoord: Vec2, resolution: Vec2): Rgb;

    /** At most about this many pixels of still, scaled up: for a twin too costly to run at full still size. */
    protected stillPixels(): number {
        return Infinity;
    }

    /** Points the reader drags over a flat figure of this half height; the picture redraws to ring the selected one. */
    protected addDragPoints(halfHeight: number, points: DragPoint[]): DragPoints {
        return new DragPoints(this.parts.canvas, { halfHeight, points, onSelectionChange: () => this.invalidate() });
    }

    protected programSpec(): ProgramSpec {
        return { scene: this.scene, defines: this.defines() };
    }

    protected draw(gl: WebGL2RenderingContext, program: Program, target: Target): void {
        setUniforms(gl, program, { u_resolution: [target.width, target.height], ...this.uniforms(target) });
        gl.drawArrays(gl.TRIANGLES, 0, 3);
    }

    protected override hasFallback(): boolean {
        return this.stillColor !== undefined;
    }

    protected override drawFallback(context: CanvasRenderingContext2D, width: number, height: number): void {
        const colorAt = this.stillColor?.bind(this);
        if (colorAt) paintStill(context, width, height, colorAt, this.stillPixels());
        this.drawOverlay();
    }
}
