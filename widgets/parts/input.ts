// The reader's hands on a canvas, the same in every widget: which way an arrow key points, how
// near a press must come to a handle to grab it, pointer capture for a drag, and a canvas's
// drawing buffer sized to its CSS box at the device's pixel ratio, that box's size kept from a ResizeObserver.
import type { Vec2 } from '../../lib/vec.ts';

/** How close, in CSS pixels, a press must be to a handle to grab it rather than act where it lands. */
export const GRAB_RADIUS_CSS = 22;

/** Shift with an arrow key goes this many times further. */
export const SHIFT_FACTOR = 5;

const ARROWS: Readonly<Record<string, Vec2>> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };

/** The direction (y up) of an arrow key, or null for any other key. */
export function arrowDirection(event: KeyboardEvent): Vec2 | null {
    return ARROWS[event.key] ?? null;
}

/** The pointer's offset from the canvas's top-left corner, in CSS pixels, and the canvas's CSS size. */
export function pointerOffset(canvas: HTMLCanvasElement, event: MouseEvent): { offset: Vec2; size: Vec2 } {
    const box = canvas.getBoundingClientRect();
    return { offset: [event.clientX - box.left, event.clientY - box.top], size: [box.width, box.height] };
}

/** A press starts a drag: the target (a canvas, or a figure's stage) keeps the pointer and takes the focus, and the page does not scroll. */
export function startDrag(target: HTMLElement, event: PointerEvent): void {
    event.preventDefault();
    target.focus({ preventScroll: true });
    target.setPointerCapture(event.pointerId);
}

// Each box's client size as its ResizeObserver last reported it. A frame drawn after a knob changed
// the readouts would otherwise read clientWidth from a dirty layout and force the page's style and
// layout pass before its draw call; kept here, that pass runs after the draw, beside the GPU's work.
const clientSizes = new WeakMap<Element, Vec2>();
let sizeObserver: ResizeObserver | null = null; // made on first use: this module is also imported outside a page

/** The element's clientWidth and clientHeight: read from layout the first time, then kept up to date by a ResizeObserver. */
export function clientSize(element: HTMLElement): Vec2 {
    let size = clientSizes.get(element);
    if (!size) {
        size = [element.clientWidth, element.clientHeight];
        clientSizes.set(element, size);
        sizeObserver ??= new ResizeObserver((entries) => {
            for (const { target } of entries) clientSizes.set(target, [target.clientWidth, target.clientHeight]);
        });
        sizeObserver.observe(element);
    }
    return size;
}

/** The drawing buffer's size for the canvas's CSS size × devicePixelRatio × scale, never below one pixel. */
export function drawingBufferSize(canvas: HTMLCanvasElement, scale = 1): Vec2 {
    const ratio = (window.devicePixelRatio || 1) * scale;
    const [width, height] = clientSize(canvas);
    return [Math.max(1, Math.round(width * ratio)), Math.max(1, Math.round(height * ratio))];
}

/** Sets the drawing buffer to drawingBufferSize(canvas, scale); returns the pixel ratio used. */
export function sizeDrawingBuffer(canvas: HTMLCanvasElement, scale = 1): number {
    const [width, height] = drawingBufferSize(canvas, scale);
    if (canvas.width !== width || canvas.height !== height) {
        canvas.width = width;
        canvas.height = height;
    }
    return (window.devicePixelRatio || 1) * scale;
}
