// Orbiting a camera by hand, the same on every 3D figure: a drag on the picture (mouse, touch or
// pen, through pointer events) turns it round its target, as do the arrow keys on the focused
// picture (Shift: further). Where the figure has them, the wheel, a two-finger pinch and + and −
// move the camera nearer and farther, and a press that does not move, or a mouse hovering, points at a pixel. A flat figure's handle
// drag (drag-points.ts) has neither the orbit nor the hover, hence this gesture of its own.
import { ORBIT_RATE, type Orbit } from '../../lib/scenes/fractals.ts';
import { type Vec2, wrapAngle } from '../../lib/vec.ts';
import { SHIFT_FACTOR, arrowDirection, pointerOffset, startDrag } from './input.ts';

export type OrbitHandlers = {
    /** How far the camera turns, in the figure's angle unit, per CSS pixel dragged and per arrow key press. */
    rate: { perPixel: number; perKey: number };
    /** Turns the camera by this much azimuth (yaw) and elevation (pitch). */
    turn(delta: Vec2): void;
    /** Points at the pixel under the pointer, given in CSS pixels from the canvas's top-left corner and its CSS size. */
    point?(offset: Vec2, size: Vec2): void;
    /** Scales the camera's distance to its target: the wheel, a pinch, and + and − on the focused picture. */
    zoom?(factor: number): void;
};

/** A press that travels less than this many CSS pixels is a tap, not a drag. */
const TAP_SLOP = 4;
const KEY_ZOOM = 0.9;
const ZOOM_KEYS: Readonly<Record<string, number>> = { '+': KEY_ZOOM, '=': KEY_ZOOM, '-': 1 / KEY_ZOOM };
/** The wheel scales the distance by e^(this × pixels scrolled): a notch of 100 px, about 0.86 or 1.16. */
const WHEEL_RATE = 0.0015;
const LINE_PIXELS = 16;

/** How far apart the two pointers of a pinch are, in CSS pixels. */
function spread(pointers: Map<number, Vec2>): number {
    const [a, b] = [...pointers.values()];
    return Math.hypot(a[0] - b[0], a[1] - b[1]);
}

export function addOrbitDrag(canvas: HTMLCanvasElement, handlers: OrbitHandlers): void {
    const { rate } = handlers;
    let drag: { pointerId: number; last: Vec2; travelled: number } | null = null;
    // The pointers down, for a pinch: two of them zoom instead of turning.
    const pointers = new Map<number, Vec2>();
    canvas.tabIndex = 0;
    canvas.addEventListener('pointerdown', (event) => {
        if (event.button !== 0) return;
        startDrag(canvas, event);
        pointers.set(event.pointerId, [event.clientX, event.clientY]);
        drag = pointers.size === 1 ? { pointerId: event.pointerId, last: [event.clientX, event.clientY], travelled: 0 } : null;
    });
    canvas.addEventListener('pointermove', (event) => {
        if (handlers.zoom && pointers.size === 2 && pointers.has(event.pointerId)) {
            const before = spread(pointers);
            pointers.set(event.pointerId, [event.clientX, event.clientY]);
            const after = spread(pointers);
            if (before > 0 && after > 0) handlers.zoom(before / after);
            return;
        }
        if (!drag) {
            if (event.pointerType === 'mouse' && handlers.point) {
                const { offset, size } = pointerOffset(canvas, event);
                handlers.point(offset, size);
            }
            return;
        }
        if (drag.pointerId !== event.pointerId) return;
        const dx = event.clientX - drag.last[0], dy = event.clientY - drag.last[1];
        drag.last = [event.clientX, event.clientY];
        drag.travelled += Math.hypot(dx, dy);
        // A figure that points at pixels waits for the slop, so a tap is not also a small turn.
        if (drag.travelled >= TAP_SLOP || !handlers.point) handlers.turn([-dx * rate.perPixel, dy * rate.perPixel]);
    });
    canvas.addEventListener('pointerup', (event) => {
        pointers.delete(event.pointerId);
        if (drag?.pointerId !== event.pointerId) return;
        if (drag.travelled < TAP_SLOP && handlers.point) {
            const { offset, size } = pointerOffset(canvas, event);
            handlers.point(offset, size);
        }
        drag = null;
    });
    for (const type of ['pointercancel', 'lostpointercapture'] as const) {
        canvas.addEventListener(type, (event) => {
            pointers.delete(event.pointerId);
            if (drag?.pointerId === event.pointerId) drag = null;
        });
    }
    if (handlers.zoom) {
        const zoom = handlers.zoom;
        canvas.addEventListener('wheel', (event) => {
            event.preventDefault();
            const pixels = event.deltaY * (event.deltaMode === WheelEvent.DOM_DELTA_LINE ? LINE_PIXELS : event.deltaMode === WheelEvent.DOM_DELTA_PAGE ? canvas.clientHeight : 1);
            zoom(Math.exp(pixels * WHEEL_RATE));
        }, { passive: false });
    }
    canvas.addEventListener('keydown', (event) => {
        const direction = arrowDirection(event);
        const zoom = handlers.zoom ? ZOOM_KEYS[event.key] : undefined;
        if (!direction && zoom === undefined) return;
        event.preventDefault();
        if (zoom !== undefined) return handlers.zoom!(zoom);
        // The camera turns the other way from the arrow, so the scene seems to turn with it.
        const step = rate.perKey * (event.shiftKey ? SHIFT_FACTOR : 1);
        handlers.turn([-direction![0] * step, direction![1] * step]);
    });
}

/** The handlers for a camera held as yaw, pitch (radians) and distance round its target: the fractals' and the playground's. */
export function yawPitchOrbit(get: () => Orbit, set: (orbit: Partial<Orbit>) => void): OrbitHandlers {
    return {
        rate: ORBIT_RATE,
        turn: ([yaw, pitch]) => set({ yaw: wrapAngle(get().yaw + yaw), pitch: get().pitch + pitch }),
        zoom: (factor) => set({ distance: get().distance * factor }),
    };
}
