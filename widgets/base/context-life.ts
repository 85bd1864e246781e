// The life of a widget's WebGL2 context: created when the figure nears the viewport, given back to
// the page's budget (lib/gl/context-budget.ts) while off screen if others need one, taken again on
// return, and rebuilt after a loss. The widget hears of each turn through ContextEvents.
import { type ContextHolder, acquireContext } from '../../lib/gl/context-budget.ts';

export type ContextEvents = {
    /** The context exists, new or restored: create what the widget keeps on the GPU. */
    setup(gl: WebGL2RenderingContext): void;
    /** The context is lost, and with it every program and texture. */
    lost(): void;
    /** A frame is due: the context is (again) there, or the canvas changed size. */
    redraw(): void;
    /** The figure came on or near the screen. */
    shown(): void;
    /** This browser gives no WebGL2. */
    missing(): void;
};

export class ContextLife implements ContextHolder {
    gl: WebGL2RenderingContext | null = null;
    private onScreen = false;
    private seenAt = 0;
    /** True while the context was given back to the page's budget. */
    private released = false;
    // Kept from creation: a lost context answers getExtension with null.
    private loseContextExtension: WEBGL_lose_context | null = null;

    constructor(figure: HTMLElement, private readonly canvas: () => HTMLCanvasElement, private readonly events: ContextEvents) {
        const near = new IntersectionObserver(
            (entries) => {
                this.onScreen = entries[entries.length - 1].isIntersecting;
                this.seenAt = performance.now();
                if (!this.onScreen) return;
                if (!this.gl) this.create();
                else if (this.released) this.reacquire();
                events.shown();
            },
            { rootMargin: '200px 0px' },
        );
        near.observe(figure);
        new ResizeObserver(() => events.redraw()).observe(canvas());
    }

    get visible(): boolean {
        return this.onScreen;
    }

    get lastSeen(): number {
        return this.seenAt;
    }

    /** A context that can draw now, or null (none yet, lost, or given back). */
    get live(): WebGL2RenderingContext | null {
        return this.gl && !this.gl.isContextLost() ? this.gl : null;
    }

    releaseContext(): void {
        this.released = true;
        this.loseContextExtension?.loseContext();
    }

    /** The context, created now if there is none yet (a test may read pixels before the figure was on screen). */
    require(): WebGL2RenderingContext {
        if (!this.gl) this.create();
        if (!this.gl) throw new Error('WebGL2 is not available');
        return this.gl;
    }

    private create(): void {
        const canvas = this.canvas();
        const gl = canvas.getContext('webgl2', { antialias: false, premultipliedAlpha: false, preserveDrawingBuffer: false });
        if (!gl) {
            this.events.missing();
            return;
        }
        this.gl = gl;
        this.loseContextExtension = gl.getExtension('WEBGL_lose_context');
        acquireContext(this);
        this.events.setup(gl);
        canvas.addEventListener('webglcontextlost', (event) => {
            // Without preventDefault the browser never offers the context back.
            event.preventDefault();
            this.events.lost();
        });
        canvas.addEventListener('webglcontextrestored', () => {
            this.released = false;
            this.events.setup(gl);
            this.events.redraw();
        });
        this.events.redraw();
    }

    private reacquire(): void {
        this.released = false;
        acquireContext(this);
        this.loseContextExtension?.restoreContext();
    }
}
