// Turning the fractals' camera around the point it looks at (Level 5): a drag by mouse, touch or pen turns it,
// and on the focused canvas the arrow keys turn it (Shift: further) and + / − move it nearer or farther.
import type { Orbit } from '../../lib/scenes/fractals.ts';
import { SHIFT_FACTOR, arrowDirection, startDrag } from './input.ts';

const RADIANS_PER_CSS_PIXEL = 0.01;
const KEY_TURN = 0.05;
const KEY_ZOOM = 0.9;
const ZOOM_KEYS: Readonly<Record<string, number>> = { '+': KEY_ZOOM, '=': KEY_ZOOM, '-': 1 / KEY_ZOOM };

/** The same direction, as an angle in [−π, π): a yaw may be turned round and round. */
export function wrapAngle(a: number): number {
    return a - 2 * Math.PI * Math.floor((a + Math.PI) / (2 * Math.PI));
}

export function addOrbitDrag(canvas: HTMLCanvasElement, get: () => Orbit, set: (orbit: Partial<Orbit>) => void): void {
    canvas.tabIndex = 0;
    let drag: { pointerId: number; x: number; y: number } | null = null;
    canvas.addEventListener('pointerdown', (event) => {
        if (event.button !== 0) return;
        startDrag(canvas, event);
        drag = { pointerId: event.pointerId, x: event.clientX, y: event.clientY };
    });
    canvas.addEventListener('pointermove', (event) => {
        if (drag?.pointerId !== event.pointerId) return;
        const orbit = get();
        set({ yaw: wrapAngle(orbit.yaw - (event.clientX - drag.x) * RADIANS_PER_CSS_PIXEL), pitch: orbit.pitch + (event.clientY - drag.y) * RADIANS_PER_CSS_PIXEL });
        drag = { ...drag, x: event.clientX, y: event.clientY };
    });
    for (const type of ['pointerup', 'pointercancel', 'lostpointercapture'] as const) {
        canvas.addEventListener(type, (event) => {
            if (drag?.pointerId === event.pointerId) drag = null;
        });
    }
    canvas.addEventListener('keydown', (event) => {
        const orbit = get();
        const arrow = arrowDirection(event);
        const zoom = ZOOM_KEYS[event.key];
        if (!arrow && zoom === undefined) return;
        event.preventDefault();
        if (zoom !== undefined) {
            set({ distance: orbit.distance * zoom });
            return;
        }
        const turn = KEY_TURN * (event.shiftKey ? SHIFT_FACTOR : 1);
        // Left turns the camera toward +yaw, up raises it.
        set({ yaw: wrapAngle(orbit.yaw - arrow![0] * turn), pitch: orbit.pitch + arrow![1] * turn });
    });
}
