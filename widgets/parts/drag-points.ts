// Points the reader can drag on a flat figure (Levels 1–2): pointer events for mouse, touch and pen,
// and the keyboard on the focused canvas — arrow keys move the selected point (Shift: five times
// further), Space or Enter selects the next one. Field coordinates come from lib/plane.ts only.
import { pointerToPlane } from '../../lib/plane.ts';
import type { Vec2 } from '../../lib/vec.ts';
import { GRAB_RADIUS_CSS, SHIFT_FACTOR, arrowDirection, pointerOffset, startDrag } from './input.ts';

export type DragPoint = {
    /** What the point is, for the canvas's spoken label, e.g. "the probe p". */
    name: string;
    get(): Vec2;
    set(point: Vec2): void;
};

export type DragOptions = {
    halfHeight: number;
    /** How far one arrow key press moves a point, in field units (0.02 unless given). */
    keyStep?: number;
    points: DragPoint[];
    /** Called when the selection or focus changes, so the picture can ring the selected point. */
    onSelectionChange(): void;
};

export class DragPoints {
    selected = 0;
    focused = false;
    private drag: { pointerId: number; offset: Vec2 } | null = null;

    constructor(private readonly canvas: HTMLCanvasElement, private readonly options: DragOptions) {
        canvas.tabIndex = 0;
        const names = options.points.map((p) => p.name).join(' and ');
        const switching = options.points.length > 1 ? '; Space switches between them' : '';
        canvas.setAttribute('aria-label', `${canvas.getAttribute('aria-label') ?? ''}: drag ${names}, or use the arrow keys${switching}`);
        canvas.addEventListener('pointerdown', (event) => this.pointerDown(event));
        canvas.addEventListener('pointermove', (event) => this.pointerMove(event));
        for (const type of ['pointerup', 'pointercancel', 'lostpointercapture'] as const) {
            canvas.addEventListener(type, (event) => {
                if (this.drag?.pointerId === event.pointerId) this.drag = null;
            });
        }
        canvas.addEventListener('keydown', (event) => this.keyDown(event));
        canvas.addEventListener('focus', () => this.setFocused(true));
        canvas.addEventListener('blur', () => this.setFocused(false));
    }

    /** The selected point's index while the canvas has focus, else −1: what the picture rings. */
    get ringed(): number {
        return this.focused ? this.selected : -1;
    }

    private fieldPoint(event: PointerEvent): Vec2 {
        const { offset, size } = pointerOffset(this.canvas, event);
        return pointerToPlane(offset, size, [this.canvas.width, this.canvas.height], this.options.halfHeight);
    }

    private pointerDown(event: PointerEvent): void {
        if (event.button !== 0) return;
        startDrag(this.canvas, event);
        const at = this.fieldPoint(event);
        const distances = this.options.points.map((p) => Math.hypot(p.get()[0] - at[0], p.get()[1] - at[1]));
        const nearest = distances.indexOf(Math.min(...distances));
        const grabRadius = (GRAB_RADIUS_CSS * 2 * this.options.halfHeight) / this.canvas.getBoundingClientRect().height;
        const point = this.options.points[nearest];
        const offset: Vec2 = distances[nearest] <= grabRadius ? [point.get()[0] - at[0], point.get()[1] - at[1]] : [0, 0];
        this.drag = { pointerId: event.pointerId, offset };
        this.select(nearest);
        point.set([at[0] + offset[0], at[1] + offset[1]]);
    }

    private pointerMove(event: PointerEvent): void {
        if (!this.drag || this.drag.pointerId !== event.pointerId) return;
        const at = this.fieldPoint(event);
        this.options.points[this.selected].set([at[0] + this.drag.offset[0], at[1] + this.drag.offset[1]]);
    }

    private keyDown(event: KeyboardEvent): void {
        const direction = arrowDirection(event);
        if (direction) {
            const step = (this.options.keyStep ?? 0.02) * (event.shiftKey ? SHIFT_FACTOR : 1);
            const point = this.options.points[this.selected];
            point.set([point.get()[0] + direction[0] * step, point.get()[1] + direction[1] * step]);
        } else if ((event.key === ' ' || event.key === 'Enter') && this.options.points.length > 1) {
            this.select((this.selected + 1) % this.options.points.length);
        } else {
            return;
        }
        event.preventDefault();
    }

    private select(index: number): void {
        if (index === this.selected) return;
        this.selected = index;
        this.options.onSelectionChange();
    }

    private setFocused(focused: boolean): void {
        this.focused = focused;
        this.options.onSelectionChange();
    }
}
