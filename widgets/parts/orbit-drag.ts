// Turning a camera around the point it looks at (Level 5): a drag by mouse, touch or pen turns it,
// and on the focused canvas the arrow keys turn it (Shift: five times further) and + / − move it nearer or farther.
import type { Orbit } from '../../lib/scenes/fractals.ts';

const RADIANS_PER_CSS_PIXEL = 0.01;
const KEY_TURN = 0.05;
const KEY_ZOOM = 0.9;

/** The same direction, as an angle in [−π, π): a yaw may be turned round and round. */
export function wrapAngle(a: number): number {
    return a - 2 * Math.PI * Math.floor((a + Math.PI) / (2 * Math.PI));
}

export function addOrbitDrag(canvas: HTMLCanvasElement, get: () => Orbit, set: (orbit: Partial<Orbit>) => void): void {
    canvas.tabIndex = 0;
    let drag: { pointerId: number; x: number; y: number } | null = null;
    canvas.addEventListener('pointerdown', (event) => {
        if (event.button !== 0) return;
        event.preventDefault();
        canvas.focus({ preventScroll: true });
        drag = { pointerId: event.pointerId, x: event.clientX, y: event.clientY };
        canvas.setPointerCapture(event.pointerId);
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
        const turn = KEY_TURN * (event.shiftKey ? 5 : 1);
        const patches: Record<string, Partial<Orbit>> = {
            ArrowLeft: { yaw: wrapAngle(orbit.yaw + turn) }, ArrowRight: { yaw: wrapAngle(orbit.yaw - turn) },
            ArrowUp: { pitch: orbit.pitch + turn }, ArrowDown: { pitch: orbit.pitch - turn },
            '+': { distance: orbit.distance * KEY_ZOOM }, '=': { distance: orbit.distance * KEY_ZOOM }, '-': { distance: orbit.distance / KEY_ZOOM },
        };
        const patch = patches[event.key];
        if (!patch) return;
        event.preventDefault();
        set(patch);
    });
}
