// The base of every WebGL2 widget: the state and its one set(), knobs bound to its fields, one
// frame per state change and none while idle or off screen, compile errors shown in the figure,
// and the twin's still when WebGL2 is missing. A picture-only widget extends FullscreenWidget.
import type { ComposedShader, Defines } from '../../lib/glsl/compose.ts';
import type { LinkedShader } from '../../lib/glsl/link.ts';
import type { Program } from '../../lib/gl/program.ts';
import { type BooleanField, type ChoiceField, type NumberField, type Schema, type StateOf, defaultState, sanitizePatch } from '../../lib/state.ts';
import { mountFigure, type FigureParts } from '../parts/figure.ts';
import { CodePanel } from '../parts/code-panel.ts';
import { addFigureActions, readPermalink, showLinkedFigure } from '../parts/actions.ts';
import { Controls, type KeysOf } from '../parts/bind.ts';
import type { Slider } from '../parts/knobs.ts';
import type { Choice } from '../parts/choice.ts';
import { sizeDrawingBuffer } from '../parts/input.ts';
import { ContextLife } from './context-life.ts';
import { ProgramCache } from './programs.ts';
import { type PixelReadback, renderOffscreen } from './offscreen.ts';
import { paintHalfSize } from './still.ts';
import { stagePicture } from '../parts/stage-picture.ts';
import type { FrameGovernor } from '../parts/frame-governor.ts';

export type WidgetState = 'loading' | 'ready' | 'error' | 'no-webgl2';

/** What a widget compiles: its scene and the defines (knobs and switched-on features) for it now. */
export type ProgramSpec = { scene: LinkedShader; defines: Defines };

/** What is being drawn: the canvas's drawing buffer (live while the next frame will replace it), or a still (Save PNG, print, an offscreen target). */
export type Target = { width: number; height: number; live: boolean };

export abstract class GLWidget<S extends Schema> {
    readonly parts: FigureParts;
    state: StateOf<S>;
    private readonly codePanel: CodePanel;
    private readonly controls: Controls<S>;
    private readonly programs = new ProgramCache();
    protected readonly governor: FrameGovernor | null = null; // a costly picture's: frames at its scale, each timed
    private readonly life: ContextLife;
    private composed: ComposedShader | null = null;
    private frameRequested = false;
    private fallbackContext: CanvasRenderingContext2D | null = null;
    private pendingDraw = true;
    private readoutsStale = true; // a change the sliders' labels and readouts do not show yet

    /** The state starts at the schema's defaults, overridden by a permalink naming this figure, which it scrolls into view. */
    constructor(readonly figure: HTMLElement, readonly schema: S) {
        this.state = { ...defaultState(schema), ...readPermalink(figure, schema) };
        this.parts = mountFigure(figure);
        showLinkedFigure(figure);
        this.codePanel = new CodePanel(this.parts.codePanel);
        this.controls = new Controls(this);
        addFigureActions(this);
        this.setStatus('loading');
        this.life = new ContextLife(figure, () => this.parts.canvas, {
            setup: (gl) => (this.governor?.reset(), this.setup(gl)),
            lost: () => (this.programs.clear(), this.setStatus('loading')),
            redraw: () => this.invalidate(),
            shown: () => this.pendingDraw && this.invalidate(),
            missing: () => this.showFallback(),
        });
        // A subclass's fields exist once its constructor returns: the knobs and readouts show the state just after.
        queueMicrotask(() => (this.controls.place(), this.stateChanged(), this.showStaleReadouts()));
    }

    /** Merges a change into the state, each value clamped to its schema, and schedules one frame. */
    set(patch: Partial<StateOf<S>> | Record<string, unknown>): void {
        this.state = { ...this.state, ...sanitizePatch(this.schema, patch) };
        this.controls.place();
        this.stateChanged();
        this.readoutsStale = true;
        if (this.fallbackContext) paintHalfSize(this.fallbackContext, (context, width, height) => this.drawFallback(context, width, height));
        else this.invalidate();
        if (!this.frameRequested) this.showStaleReadouts(); // no frame is coming (off screen, no WebGL2) to show them in
    }

    /** Draws a frame now and hands `use` the picture with every layer the reader sees over it (Save PNG, print). */
    snapshot(use: (canvas: HTMLCanvasElement) => void): void {
        if (!this.fallbackContext) this.life.ensure();
        // A saved or printed picture is a still: drawn at full resolution, whatever a moving frame's scale.
        if (this.life.live) this.frame(true, 1);
        use(stagePicture(this.parts.stage, this.parts.canvas));
    }

    /** Schedules one frame, if one is not already coming and the figure is on screen. */
    invalidate(): void {
        this.pendingDraw = true;
        if (this.frameRequested || !this.life.visible || !this.life.live) return;
        this.frameRequested = true;
        requestAnimationFrame(() => {
            this.frameRequested = false;
            this.frame();
        });
    }

    /** Draws once into an offscreen target of exactly this size (or only its pixel `only`, GL rows bottom-up) and reads it back (tests, export). */
    renderPixels(width: number, height: number, options: { float?: boolean; defines?: Defines; only?: readonly [number, number] } = {}): PixelReadback {
        const gl = this.life.require();
        // The canvas keeps its picture: the next frame sets the viewport and program again, so none is asked for.
        return renderOffscreen(gl, width, height, options.float === true, () => {
            const { scene, defines } = this.programSpec();
            const program = this.useProgram(gl, { scene, defines: { ...defines, ...options.defines } }, false);
            gl.viewport(0, 0, width, height);
            this.draw(gl, program, { width, height, live: false });
        }, options.only);
    }

    /** The composed fragment source the widget runs now (what its code panel shows). */
    get source(): ComposedShader | null { return this.composed; }

    /** What to compile for the current state. */
    protected abstract programSpec(): ProgramSpec;

    /** Draws the frame; the viewport is already set to the target. */
    protected abstract draw(gl: WebGL2RenderingContext, program: Program, target: Target): void;

    /** Lists a second program the widget runs (its vertex and fragment stages) in its code panel, after its picture's. */
    protected showProgramInPanel(name: string, stages: readonly LinkedShader[]): void {
        this.codePanel.addProgram(name, stages);
    }

    /** The drawing buffer's size relative to CSS size × devicePixelRatio; a costly scene draws fewer pixels and CSS scales them up. */
    protected resolutionScale(): number { return this.governor?.frameScale() ?? 1; }

    /** True while the picture moves on by itself: after each frame the base asks for the next. */
    protected animating(): boolean { return false; }

    /** Called after every set() and once after construction, once the bound knobs are set to the state, before the frame: what the frame needs from it (derived values, linked figures). */
    protected stateChanged(): void {}

    /**
     * Draws what lies over or beside the picture (a 2D layer, handles) in every frame, after the frame's
     * draw calls are flushed and timed, so this work runs while the GPU draws; it repaints only what changed.
     */
    protected drawOverlay(): void {}

    /** Writes the readouts for the state, after the sliders' labels: in the frame once its picture is sent, so this DOM work overlaps the GPU's. */
    protected showReadouts(): void {}

    /** Creates what the widget keeps on the GPU besides programs (textures, buffers); runs again after a context loss. */
    protected setup(_gl: WebGL2RenderingContext): void {}

    /** Whether drawFallback paints a still without WebGL2; without one the figure shows a note only. */
    protected hasFallback(): boolean { return false; }

    /** Draws a still picture with the float64 twin on a 2D canvas of this size, when WebGL2 is missing. */
    protected drawFallback(_context: CanvasRenderingContext2D, _width: number, _height: number): void {}

    /** A slider for a number field, labelled, ranged, stepped and formatted as the field says. */
    protected bindSlider(key: KeysOf<S, NumberField>, container = this.parts.knobs): Slider {
        return this.controls.slider(key, container);
    }

    /** A checkbox for a boolean field. */
    protected bindToggle(key: KeysOf<S, BooleanField>, container = this.parts.knobs): HTMLInputElement {
        return this.controls.toggle(key, container);
    }

    /** Radio buttons (or a drop-down) for a choice field, each option labelled by the field's optionLabels. */
    protected bindChoice(key: KeysOf<S, ChoiceField>, container = this.parts.knobs, kind: 'radio' | 'select' = 'radio'): Choice<string> {
        return this.controls.choice(key, container, kind);
    }

    protected setStatus(status: WidgetState): void { this.figure.dataset.state = status; }

    private showStaleReadouts(): void {
        if (!this.readoutsStale) return;
        this.readoutsStale = false;
        this.controls.showLabels();
        this.showReadouts();
    }

    private frame(force = false, scale = this.resolutionScale()): void {
        const gl = this.life.live;
        if (!gl || (!this.life.visible && !force)) return this.showStaleReadouts();
        this.pendingDraw = false;
        sizeDrawingBuffer(this.parts.canvas, scale);
        try {
            const program = this.useProgram(gl, this.programSpec(), true);
            gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
            const drawFrame = () => this.draw(gl, program, { width: gl.drawingBufferWidth, height: gl.drawingBufferHeight, live: !force });
            if (this.governor) {
                this.governor.timed(gl, drawFrame); // flushes, after a fence if it times the frame
            } else {
                drawFrame();
                gl.flush();
            }
            this.drawOverlay();
            if (this.figure.dataset.state !== 'ready') {
                this.parts.showError(null);
                this.setStatus('ready');
            }
        } catch (error) {
            this.parts.showError(error instanceof Error ? error.message : String(error));
            this.setStatus('error');
        }
        this.showStaleReadouts();
        // The base draws on demand: asking for the next frame is what keeps an animation going.
        if (this.animating()) this.invalidate();
    }

    /** Takes from the cache (or composes and compiles) and binds the program for this scene and defines. */
    private useProgram(gl: WebGL2RenderingContext, { scene, defines }: ProgramSpec, shownInPanel: boolean): Program {
        const entry = this.programs.entry(gl, scene, defines);
        if (shownInPanel && entry.composed.source !== this.composed?.source) {
            this.composed = entry.composed;
            this.codePanel.show(scene, defines, entry.composed.source);
        }
        return this.programs.use(gl, entry);
    }

    private showFallback(): void {
        this.setStatus('no-webgl2');
        const context = this.hasFallback() ? this.parts.replaceWithCanvas2D() : null;
        if (!context) return this.parts.showNoWebGL2();
        this.fallbackContext = context;
        paintHalfSize(context, (c, width, height) => this.drawFallback(c, width, height));
        this.parts.showNoWebGL2(true);
    }
}
