// Zooming and panning a magnified picture (Level 5's live glyph): drag to move, the wheel or a
// two-finger pinch to zoom about the pointer, and on the focused canvas + and − to zoom and the
// arrow keys to move. Texture coordinates come from lib/scenes/live-glyph.ts only; the pointer and
// the arrow keys are read as everywhere else (./input.ts). It keeps its own part because no other
// widget zooms: two pointers pinch here rather than drag two handles.
import { type GlyphView, panelAt, pointerToGlyph, zoomAbout } from '../../lib/scenes/live-glyph.ts';
import type { Vec2 } from '../../lib/vec.ts';
import { arrowDirection, pointerOffset, startDrag } from './input.ts';

export type ZoomPanOptions = {
    get(): GlyphView;
    set(view: GlyphView): void;
    zoomRange: readonly [number, number];
};

/** One key press zooms by this factor; one arrow press moves a tenth of what a panel shows. */
const KEY_ZOOM = 1.25;
const KEY_PAN = 0.1;
const WHEEL_RATE = 0.0015;

export class ZoomPan {
    private readonly pointers = new Map<number, Vec2>();
    private pinchPanel: 0 | 1 = 0;

    constructor(private readonly canvas: HTMLCanvasElement, private readonly options: ZoomPanOptions) {
        canvas.tabIndex = 0;
        canvas.setAttribute('aria-label', `${canvas.getAttribute('aria-label') ?? ''}: drag to move, wheel or pinch to zoom, or use + and − and the arrow keys`);
        canvas.addEventListener('pointerdown', (event) => this.pointerDown(event));
        canvas.addEventListener('pointermove', (event) => this.pointerMove(event));
        for (const type of ['pointerup', 'pointercancel', 'lostpointercapture'] as const) canvas.addEventListener(type, (event) => this.pointers.delete(event.pointerId));
        canvas.addEventListener('wheel', (event) => this.wheel(event), { passive: false });
        canvas.addEventListener('keydown', (event) => this.keyDown(event));
    }

    private offset(event: MouseEvent): Vec2 {
        return pointerOffset(this.canvas, event).offset;
    }

    private get cssSize(): Vec2 {
        const box = this.canvas.getBoundingClientRect();
        return [box.width, box.height];
    }

    private clampZoom(zoom: number): number {
        return Math.min(this.options.zoomRange[1], Math.max(this.options.zoomRange[0], zoom));
    }

    private pointerDown(event: PointerEvent): void {
        if (event.pointerType === 'mouse' && event.button !== 0) return;
        startDrag(this.canvas, event);
        this.pointers.set(event.pointerId, this.offset(event));
        if (this.pointers.size === 1) this.pinchPanel = panelAt(this.offset(event)[0], this.cssSize[0]);
    }

    private pointerMove(event: PointerEvent): void {
        const previous = this.pointers.get(event.pointerId);
        if (!previous) return;
        const before = [...this.pointers.values()];
        this.pointers.set(event.pointerId, this.offset(event));
        const after = [...this.pointers.values()];
        const view = this.options.get();
        if (after.length === 1) {
            this.options.set(this.moved(view, previous, after[0], view.zoom));
        } else {
            // Two fingers: the zoom follows their spread, and the point between them stays under them.
            const spread = (points: Vec2[]) => Math.hypot(points[0][0] - points[1][0], points[0][1] - points[1][1]);
            const middle = (points: Vec2[]): Vec2 => [(points[0][0] + points[1][0]) / 2, (points[0][1] + points[1][1]) / 2];
            const zoom = this.clampZoom((view.zoom * spread(after)) / Math.max(spread(before), 1));
            this.options.set(this.moved(view, middle(before), middle(after), zoom));
        }
    }

    /** The view zoomed to `zoom` about the texture point that was under `from`, which ends up under `to`. */
    private moved(view: GlyphView, from: Vec2, to: Vec2, zoom: number): GlyphView {
        const anchor = pointerToGlyph(from, this.cssSize, view, this.pinchPanel);
        const zoomed = zoomAbout(view, anchor, zoom);
        const landed = pointerToGlyph(to, this.cssSize, zoomed, this.pinchPanel);
        return { zoom, center: [zoomed.center[0] + anchor[0] - landed[0], zoomed.center[1] + anchor[1] - landed[1]] };
    }

    private wheel(event: WheelEvent): void {
        const view = this.options.get();
        const zoom = this.clampZoom(view.zoom * Math.exp(-event.deltaY * WHEEL_RATE));
        // At either end of the range the wheel scrolls the page, as it does everywhere else.
        if (zoom === view.zoom) return;
        event.preventDefault();
        const at = this.offset(event);
        this.pinchPanel = panelAt(at[0], this.cssSize[0]);
        this.options.set(this.moved(view, at, at, zoom));
    }

    private keyDown(event: KeyboardEvent): void {
        const view = this.options.get();
        const zooms: Record<string, number> = { '+': KEY_ZOOM, '=': KEY_ZOOM, '-': 1 / KEY_ZOOM, '−': 1 / KEY_ZOOM };
        const direction = arrowDirection(event);
        if (direction) {
            const step = KEY_PAN / view.zoom;
            this.options.set({ zoom: view.zoom, center: [view.center[0] + direction[0] * step, view.center[1] + direction[1] * step] });
        } else if (zooms[event.key]) {
            this.options.set({ zoom: this.clampZoom(view.zoom * zooms[event.key]), center: view.center });
        } else {
            return;
        }
        event.preventDefault();
    }
}
