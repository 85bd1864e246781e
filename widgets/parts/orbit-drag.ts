// Orbiting a camera by hand: a drag on the picture (mouse, touch or pen, through pointer events)
// turns it round its target, as do the arrow keys on the focused picture (Shift: further). A press
// that does not move, or a mouse hovering, points at a pixel instead; a flat figure's handle drag
// (drag-points.ts) has neither the orbit nor the hover, hence this gesture of its own.
import type { Vec2 } from '../../lib/vec.ts';
import { SHIFT_FACTOR, arrowDirection, pointerOffset, startDrag } from './input.ts';

export type OrbitHandlers = {
    /** Turns the camera by these many degrees of azimuth and elevation. */
    turn(degrees: Vec2): void;
    /** Points at the pixel under the pointer, given in CSS pixels from the canvas's top-left corner and its CSS size. */
    point(offset: Vec2, size: Vec2): void;
};

/** Degrees per CSS pixel dragged, and per arrow key press. */
const DEGREES_PER_PIXEL = 0.4;
const DEGREES_PER_KEY = 5;
/** A press that travels less than this many CSS pixels is a tap, not a drag. */
const TAP_SLOP = 4;

export function addOrbitDrag(canvas: HTMLCanvasElement, handlers: OrbitHandlers): void {
    let drag: { pointerId: number; last: Vec2; travelled: number } | null = null;
    canvas.tabIndex = 0;
    canvas.setAttribute('aria-label', `${canvas.getAttribute('aria-label') ?? ''}: drag, or use the arrow keys, to orbit the camera; point at a pixel to show its ray`);
    canvas.addEventListener('pointerdown', (event) => {
        if (event.button !== 0) return;
        startDrag(canvas, event);
        drag = { pointerId: event.pointerId, last: [event.clientX, event.clientY], travelled: 0 };
    });
    canvas.addEventListener('pointermove', (event) => {
        if (!drag) {
            if (event.pointerType === 'mouse') {
                const { offset, size } = pointerOffset(canvas, event);
                handlers.point(offset, size);
            }
            return;
        }
        if (drag.pointerId !== event.pointerId) return;
        const dx = event.clientX - drag.last[0], dy = event.clientY - drag.last[1];
        drag.last = [event.clientX, event.clientY];
        drag.travelled += Math.hypot(dx, dy);
        if (drag.travelled >= TAP_SLOP) handlers.turn([-dx * DEGREES_PER_PIXEL, dy * DEGREES_PER_PIXEL]);
    });
    canvas.addEventListener('pointerup', (event) => {
        if (drag?.pointerId !== event.pointerId) return;
        if (drag.travelled < TAP_SLOP) {
            const { offset, size } = pointerOffset(canvas, event);
            handlers.point(offset, size);
        }
        drag = null;
    });
    for (const type of ['pointercancel', 'lostpointercapture'] as const) {
        canvas.addEventListener(type, (event) => {
            if (drag?.pointerId === event.pointerId) drag = null;
        });
    }
    canvas.addEventListener('keydown', (event) => {
        const direction = arrowDirection(event);
        if (!direction) return;
        event.preventDefault();
        // The camera turns the other way from the arrow, so the scene seems to turn with it.
        const step = DEGREES_PER_KEY * (event.shiftKey ? SHIFT_FACTOR : 1);
        handlers.turn([-direction[0] * step, direction[1] * step]);
    });
}
