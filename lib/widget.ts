// The base of every WebGL2 widget: it owns the canvas and its context (created when the figure
// nears the viewport), sizes the drawing buffer to CSS size × devicePixelRatio, draws one frame per
// state change and none while idle or off-screen, survives context loss, and shows compile errors
// and a missing WebGL2 in the figure instead of a blank canvas.
import { type ComposedShader, type Defines, composeShader } from './glsl/compose.ts';
import type { LinkedShader } from './glsl/link.ts';
import { type Program, createProgram } from './gl/program.ts';
import { acquireContext } from './gl/context-budget.ts';
import { type Schema, type StateOf, defaultState, sanitizePatch } from './state.ts';
import { mountFigure, type FigureParts } from '../widgets/parts/figure.ts';
import { CodePanel } from '../widgets/parts/code-panel.ts';
import { addFigureActions, readPermalink } from '../widgets/parts/actions.ts';
import fullscreenVertex from '../shaders/common/fullscreen.vert';

export type WidgetState = 'loading' | 'ready' | 'error' | 'no-webgl2';

/** What a widget compiles: its scene and the defines (knobs and switched-on features) for it now. */
export type ProgramSpec = { scene: LinkedShader; defines: Defines };

/** The size of what is being drawn: the canvas's drawing buffer, or an offscreen target in tests. */
export type Target = { width: number; height: number };

export type PixelReadback = { width: number; height: number; data: Uint8Array | Float32Array };

const PROGRAM_CACHE_SIZE = 8;

export abstract class GLWidget<S extends Schema> {
    readonly figure: HTMLElement;
    readonly parts: FigureParts;
    readonly schema: S;
    state: StateOf<S>;
    protected gl: WebGL2RenderingContext | null = null;
    private readonly codePanel: CodePanel;
    private readonly programs = new Map<string, Program>();
    private composed: ComposedShader | null = null;
    private onScreen = false;
    private seenAt = 0;
    /** True while the context was given back to the page's budget (see gl/context-budget.ts). */
    private released = false;
    // Kept from creation: a lost context answers getExtension with null.
    private loseContextExtension: WEBGL_lose_context | null = null;
    private frameRequested = false;
    private fallbackContext: CanvasRenderingContext2D | null = null;
    private pendingDraw = true;

    /** The state starts at the schema's defaults, overridden by a permalink naming this figure. */
    constructor(figure: HTMLElement, schema: S) {
        this.figure = figure;
        this.schema = schema;
        this.state = { ...defaultState(schema), ...readPermalink(figure, schema) };
        this.parts = mountFigure(figure);
        this.codePanel = new CodePanel(this.parts.codePanel);
        addFigureActions(this);
        this.setStatus('loading');
        this.observe();
    }

    /** Merges a change into the state, each value clamped to its schema, and schedules one frame. */
    set(patch: Partial<StateOf<S>> | Record<string, unknown>): void {
        this.state = { ...this.state, ...sanitizePatch(this.schema, patch) };
        this.stateChanged();
        if (this.fallbackContext) this.paintFallback(this.fallbackContext);
        else this.invalidate();
    }

    /** Draws a frame now and hands the canvas's picture to `use` while it is still valid. */
    snapshot(use: (canvas: HTMLCanvasElement) => void): void {
        // A figure never scrolled near has no context yet; printing the page still needs its picture.
        if (!this.gl && !this.fallbackContext) this.createContext();
        if (this.gl && !this.gl.isContextLost()) this.frame(true);
        use(this.parts.canvas);
    }

    /** Schedules one frame, if one is not already coming and the figure is on screen. */
    invalidate(): void {
        this.pendingDraw = true;
        if (this.frameRequested || !this.onScreen || !this.gl || this.gl.isContextLost()) return;
        this.frameRequested = true;
        requestAnimationFrame(() => {
            this.frameRequested = false;
            this.frame();
        });
    }

    /** Draws once into an offscreen target of exactly this size and reads it back (tests, export). */
    renderPixels(width: number, height: number, options: { float?: boolean; defines?: Defines } = {}): PixelReadback {
        const gl = this.requireContext();
        const float = options.float === true;
        if (float && !gl.getExtension('EXT_color_buffer_float')) throw new Error('EXT_color_buffer_float is missing');
        const texture = gl.createTexture();
        gl.bindTexture(gl.TEXTURE_2D, texture);
        gl.texStorage2D(gl.TEXTURE_2D, 1, float ? gl.RGBA32F : gl.RGBA8, width, height);
        const framebuffer = gl.createFramebuffer();
        gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
        try {
            const program = this.useProgram({ ...this.programSpec().defines, ...options.defines }, false);
            gl.viewport(0, 0, width, height);
            this.draw(gl, program, { width, height });
            const data = float ? new Float32Array(width * height * 4) : new Uint8Array(width * height * 4);
            gl.readPixels(0, 0, width, height, gl.RGBA, float ? gl.FLOAT : gl.UNSIGNED_BYTE, data);
            return { width, height, data };
        } finally {
            gl.bindFramebuffer(gl.FRAMEBUFFER, null);
            gl.deleteFramebuffer(framebuffer);
            gl.deleteTexture(texture);
            this.invalidate();
        }
    }

    /** The composed fragment source the widget runs now (what its code panel shows). */
    get source(): ComposedShader | null {
        return this.composed;
    }

    /** What to compile for the current state. */
    protected abstract programSpec(): ProgramSpec;

    /** Draws the frame; the viewport is already set to the target. */
    protected abstract draw(gl: WebGL2RenderingContext, program: Program, target: Target): void;

    /** The drawing buffer's size relative to CSS size × devicePixelRatio; a costly scene draws fewer pixels and CSS scales them up. */
    protected resolutionScale(): number {
        return 1;
    }

    /** Called after every set(): readouts and knobs follow the state here. */
    protected stateChanged(): void {}

    /** Creates what the widget keeps on the GPU besides programs (textures, buffers); runs again after a context loss. */
    protected setup(_gl: WebGL2RenderingContext): void {}

    /** Draws a still picture with the float64 twin when WebGL2 is missing; without it the figure shows a note only. */
    protected drawFallback?(context: CanvasRenderingContext2D, width: number, height: number): void;

    protected setStatus(status: WidgetState): void {
        this.figure.dataset.state = status;
    }

    private frame(force = false): void {
        const gl = this.gl;
        if (!gl || gl.isContextLost() || (!this.onScreen && !force)) return;
        this.pendingDraw = false;
        this.resizeDrawingBuffer();
        try {
            const program = this.useProgram(this.programSpec().defines, true);
            gl.viewport(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight);
            this.draw(gl, program, { width: gl.drawingBufferWidth, height: gl.drawingBufferHeight });
            this.parts.showError(null);
            this.setStatus('ready');
        } catch (error) {
            this.parts.showError(error instanceof Error ? error.message : String(error));
            this.setStatus('error');
        }
    }

    /** Compiles (or takes from the cache) and binds the program for these defines. */
    private useProgram(defines: Defines, shownInPanel: boolean): Program {
        const gl = this.requireContext();
        const spec = this.programSpec();
        const composed = composeShader(spec.scene, defines);
        if (shownInPanel && composed.source !== this.composed?.source) {
            this.composed = composed;
            this.codePanel.show(spec.scene, defines, composed.source);
        }
        let program = this.programs.get(composed.source);
        if (!program) {
            program = createProgram(gl, composeShader(fullscreenVertex), composed);
            this.programs.set(composed.source, program);
            if (this.programs.size > PROGRAM_CACHE_SIZE) this.evictOldestProgram(gl);
        }
        gl.useProgram(program.id);
        return program;
    }

    private evictOldestProgram(gl: WebGL2RenderingContext): void {
        const [source, program] = this.programs.entries().next().value!;
        gl.deleteProgram(program.id);
        this.programs.delete(source);
    }

    private requireContext(): WebGL2RenderingContext {
        if (!this.gl) this.createContext();
        if (!this.gl) throw new Error('WebGL2 is not available');
        return this.gl;
    }

    get visible(): boolean {
        return this.onScreen;
    }

    get lastSeen(): number {
        return this.seenAt;
    }

    releaseContext(): void {
        this.released = true;
        this.loseContextExtension?.loseContext();
    }

    private observe(): void {
        const near = new IntersectionObserver(
            (entries) => {
                this.onScreen = entries[entries.length - 1].isIntersecting;
                this.seenAt = performance.now();
                if (!this.onScreen) return;
                if (!this.gl) this.createContext();
                else if (this.released) this.reacquireContext();
                if (this.pendingDraw) this.invalidate();
            },
            { rootMargin: '200px 0px' },
        );
        near.observe(this.figure);
        new ResizeObserver(() => this.invalidate()).observe(this.parts.canvas);
    }

    private createContext(): void {
        const canvas = this.parts.canvas;
        const gl = canvas.getContext('webgl2', { antialias: false, premultipliedAlpha: false, preserveDrawingBuffer: false });
        if (!gl) {
            this.showFallback();
            return;
        }
        this.gl = gl;
        this.loseContextExtension = gl.getExtension('WEBGL_lose_context');
        acquireContext(this);
        this.setup(gl);
        canvas.addEventListener('webglcontextlost', (event) => {
            // Without preventDefault the browser never offers the context back.
            event.preventDefault();
            this.programs.clear();
            this.setStatus('loading');
        });
        canvas.addEventListener('webglcontextrestored', () => {
            this.released = false;
            this.setup(gl);
            this.pendingDraw = true;
            this.invalidate();
        });
        this.invalidate();
    }

    private reacquireContext(): void {
        this.released = false;
        acquireContext(this);
        this.loseContextExtension?.restoreContext();
    }

    private showFallback(): void {
        this.setStatus('no-webgl2');
        const context = this.drawFallback && this.parts.replaceWithCanvas2D();
        if (!context || !this.drawFallback) {
            this.parts.showNoWebGL2();
            return;
        }
        this.fallbackContext = context;
        this.paintFallback(context);
        this.parts.showNoWebGL2(true);
    }

    // Half the CSS size: the twin runs on the CPU, and a coarse still is enough.
    private paintFallback(context: CanvasRenderingContext2D): void {
        const { canvas } = context;
        canvas.width = Math.max(1, Math.round(canvas.clientWidth / 2));
        canvas.height = Math.max(1, Math.round(canvas.clientHeight / 2));
        this.drawFallback?.(context, canvas.width, canvas.height);
    }

    private resizeDrawingBuffer(): void {
        const canvas = this.parts.canvas;
        const ratio = (window.devicePixelRatio || 1) * this.resolutionScale();
        const width = Math.max(1, Math.round(canvas.clientWidth * ratio));
        const height = Math.max(1, Math.round(canvas.clientHeight * ratio));
        if (canvas.width !== width || canvas.height !== height) {
            canvas.width = width;
            canvas.height = height;
        }
    }
}
