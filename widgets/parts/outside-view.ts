// The look-at camera's outside view: the scene seen by a fixed observer on a 2D canvas, with the
// camera, its frustum and a sparse grid of its rays marching, sphere by sphere, to where they land;
// the highlighted pixel's ray drawn bright. Arrow keys on it move the highlighted pixel.
import { LOOK, type Orbit, type RayPath, rayPath } from '../../lib/scenes/look-at-camera.ts';
import { frustum, project, projectedRadius, rayEnd, sceneLines, sparseGrid } from '../../lib/scenes/outside-view.ts';
import type { Vec2, Vec3 } from '../../lib/vec.ts';
import { along } from '../../lib/vec.ts';
import { cpuContext } from './cpu-canvas.ts';
import { element } from './figure.ts';
import { drawingBufferSize } from './input.ts';

const INK = { scene: 'rgba(200, 210, 225, 0.35)', sphere: 'rgba(242, 150, 90, 0.9)', sphereFill: 'rgba(242, 150, 90, 0.3)', box: 'rgba(110, 165, 240, 0.9)',
    camera: '#ffffff', ray: 'rgba(120, 220, 160, 0.55)', picked: '#7dffa8', spheres: 'rgba(125, 255, 168, 0.4)', faintSpheres: 'rgba(120, 220, 160, 0.07)', label: 'rgba(200, 210, 225, 0.7)' };

export class OutsideView {
    readonly canvas = element('canvas', 'outside-view');
    private readonly context: CanvasRenderingContext2D | null;
    private shown: number[] = [];

    constructor(stage: HTMLElement, private readonly movePicked: (step: Vec2) => void) {
        this.canvas.tabIndex = 0;
        this.canvas.setAttribute('role', 'img');
        this.canvas.setAttribute('aria-label', 'The scene from outside: the camera, its frustum and its rays; the arrow keys move the highlighted pixel');
        this.canvas.addEventListener('keydown', (event) => this.keyDown(event));
        stage.append(this.canvas);
        this.context = cpuContext(this.canvas);
    }

    /** Repaints for this camera, if anything it shows changed; aspect is the picture's width / height, picked the highlighted pixel's screen point. */
    draw(orbit: Orbit, aspect: number, picked: Vec2): void {
        const c = this.context;
        if (!c) return;
        const ratio = window.devicePixelRatio || 1;
        const [width, height] = drawingBufferSize(this.canvas);
        const shows = [orbit.azimuth, orbit.elevation, orbit.focal, aspect, ...picked, width, height, ratio];
        if (shows.every((x, i) => x === this.shown[i])) return;
        this.shown = shows;
        if (this.canvas.width !== width || this.canvas.height !== height) [this.canvas.width, this.canvas.height] = [width, height];
        const unit = Math.min(width, height) / 2;
        const toCanvas = (p: Vec3): [number, number] | null => {
            const q = project(p);
            return q && [width / 2 + q.at[0] * unit, height / 2 - q.at[1] * unit];
        };
        // Styles are set only when they change: a colour string is parsed each time it is set, and the view sets some 1,400.
        let [strokeNow, widthNow, fillNow] = ['', 0, ''];
        const stroke = (style: string, widthPx: number) => {
            if (style !== strokeNow) c.strokeStyle = strokeNow = style;
            if (widthPx !== widthNow) c.lineWidth = (widthNow = widthPx) * ratio;
            c.stroke();
        };
        const fill = (style: string) => {
            if (style !== fillNow) c.fillStyle = fillNow = style;
            c.fill();
        };
        const line = (a: Vec3, b: Vec3, style: string, widthPx = 1) => {
            const [pa, pb] = [toCanvas(a), toCanvas(b)];
            if (!pa || !pb) return;
            c.beginPath();
            c.moveTo(...pa);
            c.lineTo(...pb);
            stroke(style, widthPx);
        };
        const circle = (centre: Vec3, r: number, style: string, filled = false) => {
            const q = project(centre), at = toCanvas(centre);
            if (!q || !at) return;
            c.beginPath();
            c.arc(at[0], at[1], Math.max(projectedRadius(r, q.depth) * unit, 0.5), 0, 2 * Math.PI);
            if (filled) fill(style); else stroke(style, 1);
        };
        c.fillStyle = fillNow = '#07090c';
        c.fillRect(0, 0, width, height);
        const lines = sceneLines();
        lines.slice(0, 14).forEach(([a, b]) => line(a, b, INK.scene));
        lines.slice(14).forEach(([a, b]) => line(a, b, INK.box, 1.5));
        circle(LOOK.sphere.centre, LOOK.sphere.radius, INK.sphereFill, true);
        circle(LOOK.sphere.centre, LOOK.sphere.radius, INK.sphere);
        const view = frustum(orbit, aspect);
        for (const corner of view.corners) line(view.eye, corner, INK.camera);
        view.corners.forEach((corner, i) => line(corner, view.corners[(i + 1) % 4], INK.camera, 1.5));
        for (const uv of sparseGrid(aspect)) this.drawRay(rayPath(orbit, uv), line, circle, false);
        this.drawRay(rayPath(orbit, picked), line, circle, true);
        circle(view.eye, 0.06, INK.camera, true);
        c.fillStyle = INK.label;
        c.font = `${12 * ratio}px system-ui, sans-serif`;
        c.fillText('outside view: the camera, its frustum and its rays', 8 * ratio, 18 * ratio);
    }

    private drawRay(path: RayPath, line: (a: Vec3, b: Vec3, style: string, w?: number) => void,
        circle: (centre: Vec3, r: number, style: string, fill?: boolean) => void, picked: boolean): void {
        line(path.eye, rayEnd(path), picked ? INK.picked : INK.ray, picked ? 2 : 1);
        for (const { t, d } of path.samples) {
            circle(along(path.eye, path.rd, t), d, picked ? INK.spheres : INK.faintSpheres);
            circle(along(path.eye, path.rd, t), 0.015, picked ? INK.picked : INK.ray, true);
        }
        if (path.march.status === 'hit') circle(rayEnd(path), picked ? 0.06 : 0.035, picked ? INK.picked : INK.ray, true);
    }

    private keyDown(event: KeyboardEvent): void {
        const move = ({ ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] } as Record<string, Vec2>)[event.key];
        if (!move) return;
        event.preventDefault();
        const step = event.shiftKey ? 0.25 : 0.05;
        this.movePicked([move[0] * step, move[1] * step]);
    }
}
