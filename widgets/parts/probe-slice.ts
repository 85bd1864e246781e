// The renderer's probe, drawn flat: the field in the plane that holds the probed pixel's ray and
// the direction toward the sun, the primary march's yellow safety circles, the shadow march's
// circles from the hit, its closest approach ringed, and the cone of sunlight that sets the penumbra.
import { distanceColor } from '../../lib/color.ts';
import type { Probe } from '../../lib/render/probe.ts';
import { probePlane } from '../../lib/render/probe.ts';
import { HERO, heroMap } from '../../lib/scenes/hero.ts';
import { planeCoordinates, planePoint } from '../../lib/scenes/blob.ts';
import { type Vec2, add, along, scale } from '../../lib/vec.ts';
import { cpuContext } from './cpu-canvas.ts';
import { element } from './figure.ts';
import { clientSize } from './input.ts';
import { paintPixels } from '../base/still.ts';

const FIELD_PIXELS = 14_000; // the painted field, scaled up: enough to read the shapes
const YELLOW = '#f5d547';
const SUNLIT = '#fff1c9';
const VIEW_APPROACH = 1.6; // plane units of the primary ray shown before its hit

export class ProbeSlice {
    readonly canvas = element('canvas', 'probe-slice');
    private readonly field = element('canvas');
    /** The field scaled up to the canvas's pixels: scaling it smoothly costs some 1.3 ms, a copy of it next to nothing. */
    private readonly backdrop = element('canvas');
    /** The view the backdrop holds: a knob that moves only the marches' numbers (k) paints it no more. */
    private painted = '';

    constructor(container: HTMLElement) {
        this.canvas.setAttribute('role', 'img');
        container.append(this.canvas);
    }

    draw(probe: Probe, k: number): void {
        const ratio = window.devicePixelRatio || 1;
        const [width, height] = clientSize(this.canvas);
        const size: Vec2 = [Math.max(1, width), Math.max(1, height)];
        const [pixelsWide, pixelsHigh] = [Math.round(size[0] * ratio), Math.round(size[1] * ratio)];
        // A canvas given its size again is cleared and its context reset: only a new size is set (the opaque backdrop covers the last picture).
        if (this.canvas.width !== pixelsWide || this.canvas.height !== pixelsHigh) [this.canvas.width, this.canvas.height] = [pixelsWide, pixelsHigh];
        const context = cpuContext(this.canvas);
        if (!context) return;
        context.setTransform(1, 0, 0, 1, 0, 0);
        const plane = probePlane(probe);
        const shadow = probe.hit?.shadow ?? null;
        const hitQ = planeCoordinates(plane, along(probe.ro, probe.rd, probe.march.t));
        const sun = planeCoordinates(plane, add(plane.origin, HERO.sunDirection));
        const shadowStart = shadow ? planeCoordinates(plane, shadow.origin) : hitQ;
        const shadowEnd = shadow ? add(shadowStart, scale(sun, shadow.visits.at(-1)?.t ?? 0)) : hitQ;
        // The view: the end of the primary march, its hit and the whole shadow march, with a margin, at the canvas's aspect.
        const approach = probe.hit ? Math.max(0, probe.march.t - VIEW_APPROACH) : 0;
        const xs = [approach, Math.min(hitQ[0], HERO.march.far), shadowEnd[0]];
        const ys = [0, hitQ[1], shadowEnd[1]];
        const centre: Vec2 = [(Math.min(...xs) + Math.max(...xs)) / 2, (Math.min(...ys) + Math.max(...ys)) / 2];
        const span = Math.max((Math.max(...xs) - Math.min(...xs) + 0.6) / size[0], (Math.max(...ys) - Math.min(...ys) + 0.6) / size[1]);
        const toCanvas = (q: Vec2): Vec2 => [size[0] / 2 + (q[0] - centre[0]) / span, size[1] / 2 - (q[1] - centre[1]) / span];

        this.paintBackdrop(plane, centre, span, size);
        context.drawImage(this.backdrop, 0, 0);
        context.setTransform(ratio, 0, 0, ratio, 0, 0);

        context.lineWidth = 1.5;
        context.strokeStyle = 'rgba(255, 255, 255, 0.6)';
        context.setLineDash([5, 5]);
        line(context, toCanvas([0, 0]), toCanvas(hitQ));
        context.setLineDash([]);
        circles(context, probe.visits.map((v) => ({ centre: toCanvas([v.t, 0]), radius: Math.max(v.d, 0) / span })), YELLOW);

        if (shadow) {
            const cone = Math.atan(1 / k); // sunlight arrives from within this angle of the sun's direction
            const start = toCanvas(shadowStart);
            const reach = (shadow.visits.at(-1)?.t ?? 0) / span;
            const angle = Math.atan2(-sun[1], sun[0]);
            context.fillStyle = 'rgba(255, 241, 201, 0.16)';
            context.beginPath();
            context.moveTo(start[0], start[1]);
            context.arc(start[0], start[1], reach, angle - cone, angle + cone);
            context.closePath();
            context.fill();
            context.strokeStyle = 'rgba(255, 241, 201, 0.7)';
            line(context, start, toCanvas(shadowEnd));
            circles(context, shadow.visits.map((v) => ({ centre: toCanvas(add(shadowStart, scale(sun, v.t))), radius: Math.max(v.d, 0) / span })), SUNLIT);
            if (shadow.closest) {
                const at = toCanvas(add(shadowStart, scale(sun, shadow.closest.t)));
                context.lineWidth = 3;
                context.strokeStyle = '#ffffff';
                context.beginPath();
                context.arc(at[0], at[1], Math.max(shadow.closest.d / span, 3), 0, 2 * Math.PI);
                context.stroke();
                context.lineWidth = 1.5;
            }
        }
        dot(context, toCanvas([0, 0]), 5, '#ffffff');
        if (probe.hit) dot(context, toCanvas(hitQ), 5, '#ffffff');
    }

    private paintBackdrop(plane: ReturnType<typeof probePlane>, centre: Vec2, span: number, size: Vec2): void {
        const [width, height] = [this.canvas.width, this.canvas.height];
        const view = JSON.stringify([plane, centre, span, size, width, height]);
        if (view === this.painted) return;
        const backdrop = cpuContext(this.backdrop);
        if (!backdrop || !this.paintField(plane, centre, span, size)) return;
        this.painted = view;
        [this.backdrop.width, this.backdrop.height] = [width, height];
        backdrop.imageSmoothingQuality = 'high';
        backdrop.drawImage(this.field, 0, 0, width, height);
    }

    /** The field in the plane at about FIELD_PIXELS pixels; false without a 2D context. */
    private paintField(plane: ReturnType<typeof probePlane>, centre: Vec2, span: number, size: Vec2): boolean {
        const scaleDown = Math.min(1, Math.sqrt(FIELD_PIXELS / (size[0] * size[1])));
        this.field.width = Math.max(1, Math.round(size[0] * scaleDown));
        this.field.height = Math.max(1, Math.round(size[1] * scaleDown));
        const context = cpuContext(this.field);
        if (!context) return false;
        const map = heroMap(HERO.stillTime);
        const unit = span / scaleDown; // plane units per field pixel
        paintPixels(context, this.field.width, this.field.height, ([x, y]) => {
            const q: Vec2 = [centre[0] + (x - this.field.width / 2) * unit, centre[1] + (y - this.field.height / 2) * unit];
            return distanceColor(map(planePoint(plane, q)), unit).map((c) => 0.38 * c) as [number, number, number];
        });
        return true;
    }
}

function circles(context: CanvasRenderingContext2D, list: { centre: Vec2; radius: number }[], color: string): void {
    context.strokeStyle = color;
    for (const { centre, radius } of list) {
        context.globalAlpha = 0.85;
        context.beginPath();
        context.arc(centre[0], centre[1], radius, 0, 2 * Math.PI);
        context.stroke();
        context.globalAlpha = 1;
        dot(context, centre, 2.5, color);
    }
}

function line(context: CanvasRenderingContext2D, from: Vec2, to: Vec2): void {
    context.beginPath();
    context.moveTo(from[0], from[1]);
    context.lineTo(to[0], to[1]);
    context.stroke();
}

function dot(context: CanvasRenderingContext2D, at: Vec2, radius: number, fill: string): void {
    context.fillStyle = fill;
    context.beginPath();
    context.arc(at[0], at[1], radius, 0, 2 * Math.PI);
    context.fill();
}
