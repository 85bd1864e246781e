// The stepper's drawing layer over its WebGL picture: the ray, each step's yellow safety circle
// and the point reached, drawn from the float64 twin; and the handles the reader drags (the ray's
// start and its aim) with pointer events, or moves with the keyboard.
import { type Vec2, add, scale, sub, wrapAngle } from '../../lib/vec.ts';
import { type PlaneRay, rayDirection2, stepperCanvasPoint, stepperPixelSize, stepperPoint } from '../../lib/scenes/sphere-stepper.ts';
import { element } from './figure.ts';
import { GRAB_RADIUS_CSS, arrowDirection, clientSize, pointerOffset, sizeDrawingBuffer, startDrag } from './input.ts';
import { sameNumbers } from './same-numbers.ts';

/** One evaluation of the march: where along the ray, and the safe radius the field gave there. */
export type Visit = { t: number; d: number };

const AIM_LENGTH = 0.42; // plane units from the start to the aim handle
const START_MARGIN_CSS = 10; // the start handle's radius and ring, kept inside the picture
const MOVE_STEP = 0.05;
const TURN_STEP = Math.PI / 180;

export type OverlayInput = {
    /** The ray as it is now (read on every event, so fast key presses build on each other). */
    ray(): PlaneRay;
    /** The reader moved or turned the ray. */
    onRay(ray: PlaneRay): void;
};

export class StepperOverlay {
    readonly canvas = element('canvas', 'stepper-overlay');
    private dragging: 'origin' | 'aim' | null = null;
    /** What the canvas holds: its size and the ray and visits drawn on it. */
    private shown: number[] = [];

    constructor(stage: HTMLElement, private readonly input: OverlayInput) {
        this.canvas.tabIndex = 0;
        this.canvas.setAttribute('role', 'application');
        this.canvas.setAttribute('aria-label', 'The ray: drag its start or aim it with the pointer; arrow keys move the start, Q and E or Shift with left and right arrows turn it');
        stage.append(this.canvas);
        this.canvas.addEventListener('pointerdown', (event) => this.pointerDown(event));
        this.canvas.addEventListener('pointermove', (event) => this.pointerMove(event));
        const release = () => (this.dragging = null);
        this.canvas.addEventListener('pointerup', release);
        this.canvas.addEventListener('pointercancel', release);
        this.canvas.addEventListener('keydown', (event) => this.keyDown(event));
        // A 2D context the browser dropped comes back blank.
        this.canvas.addEventListener('contextrestored', () => (this.shown = []));
    }

    /**
     * Draws the ray and the first `shown` visits; sizes itself to the stage at the device's pixel ratio.
     * Only when what it shows changed: each redraw is rastered and composited again in the next frame.
     */
    draw(ray: PlaneRay, visits: readonly Visit[], shown: number): void {
        const ratio = sizeDrawingBuffer(this.canvas);
        const { width, height } = this.canvas;
        const size = clientSize(this.canvas);
        const shows = [width, height, ratio, ...size, ...ray.origin, ray.angle, ...visits.slice(0, shown).flatMap((v) => [v.t, v.d])];
        if (sameNumbers(shows, this.shown)) return;
        const context = this.canvas.getContext('2d');
        if (!context) return;
        this.shown = shows;
        context.setTransform(1, 0, 0, 1, 0, 0);
        context.clearRect(0, 0, width, height);
        context.setTransform(ratio, 0, 0, ratio, 0, 0);
        const toCanvas = (q: Vec2) => stepperCanvasPoint(q, size);
        const perUnit = 1 / stepperPixelSize(size);
        const direction = rayDirection2(ray.angle);
        const start = toCanvas(ray.origin);
        const end = toCanvas(add(ray.origin, scale(direction, 20)));

        context.lineWidth = 1.5;
        context.strokeStyle = 'rgba(255, 255, 255, 0.55)';
        context.setLineDash([5, 5]);
        line(context, start, end);
        context.setLineDash([]);

        for (const visit of visits.slice(0, shown)) {
            const centre = toCanvas(add(ray.origin, scale(direction, visit.t)));
            const radius = Math.max(0, visit.d) * perUnit;
            context.fillStyle = 'rgba(245, 213, 71, 0.10)';
            context.strokeStyle = 'rgba(245, 213, 71, 0.95)';
            context.beginPath();
            context.arc(centre[0], centre[1], radius, 0, 2 * Math.PI);
            context.fill();
            context.stroke();
            dot(context, centre, 3, '#f5d547', '#0e1117');
        }
        const aim = toCanvas(add(ray.origin, scale(direction, AIM_LENGTH)));
        context.strokeStyle = '#ffffff';
        context.lineWidth = 2;
        line(context, start, aim);
        dot(context, aim, 5, '#0e1117', '#ffffff');
        dot(context, start, 7, '#ffffff', '#0e1117');
    }

    /** The ray with its start moved inside what the canvas shows at its aspect now, so touch can always grab it again. */
    private keepVisible(ray: PlaneRay): PlaneRay {
        const size = clientSize(this.canvas);
        if (size[0] <= 2 * START_MARGIN_CSS || size[1] <= 2 * START_MARGIN_CSS) return ray;
        const low = stepperPoint([START_MARGIN_CSS, START_MARGIN_CSS], size);
        const high = stepperPoint([size[0] - START_MARGIN_CSS, size[1] - START_MARGIN_CSS], size);
        const inside = (v: number, i: number) => Math.min(high[i], Math.max(low[i], v));
        return { ...ray, origin: [inside(ray.origin[0], 0), inside(ray.origin[1], 1)] };
    }

    private planePoint(event: PointerEvent): Vec2 {
        const { offset, size } = pointerOffset(this.canvas, event);
        return stepperPoint([offset[0], size[1] - offset[1]], size);
    }

    private pointerDown(event: PointerEvent): void {
        const { offset, size } = pointerOffset(this.canvas, event);
        const start = stepperCanvasPoint(this.input.ray().origin, size);
        this.dragging = Math.hypot(offset[0] - start[0], offset[1] - start[1]) <= GRAB_RADIUS_CSS ? 'origin' : 'aim';
        startDrag(this.canvas, event);
        this.pointerMove(event);
    }

    private pointerMove(event: PointerEvent): void {
        if (!this.dragging) return;
        const q = this.planePoint(event);
        const ray = this.input.ray();
        if (this.dragging === 'origin') {
            this.input.onRay(this.keepVisible({ ...ray, origin: q }));
        } else {
            const toward = sub(q, ray.origin);
            if (Math.hypot(toward[0], toward[1]) > 1e-6) this.input.onRay({ ...ray, angle: Math.atan2(toward[1], toward[0]) });
        }
    }

    private keyDown(event: KeyboardEvent): void {
        const turn = { q: 1, Q: 1, e: -1, E: -1 }[event.key] ??
            (event.shiftKey ? { ArrowLeft: 1, ArrowRight: -1 }[event.key] : undefined);
        const move = event.shiftKey ? null : arrowDirection(event);
        const ray = this.input.ray();
        if (turn !== undefined) {
            this.input.onRay({ ...ray, angle: wrapAngle(ray.angle + turn * TURN_STEP) });
        } else if (move) {
            this.input.onRay(this.keepVisible({ ...ray, origin: add(ray.origin, scale(move, MOVE_STEP)) }));
        } else {
            return;
        }
        event.preventDefault();
    }
}

function line(context: CanvasRenderingContext2D, from: Vec2, to: Vec2): void {
    context.beginPath();
    context.moveTo(from[0], from[1]);
    context.lineTo(to[0], to[1]);
    context.stroke();
}

function dot(context: CanvasRenderingContext2D, at: Vec2, radius: number, fill: string, ring: string): void {
    context.beginPath();
    context.arc(at[0], at[1], radius, 0, 2 * Math.PI);
    context.fillStyle = fill;
    context.fill();
    context.lineWidth = 2;
    context.strokeStyle = ring;
    context.stroke();
}
