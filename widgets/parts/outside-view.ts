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

/** A sphere in the scene, drawn as the circle it projects to. */
type Circle = { centre: Vec3; r: number };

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
        const toCanvas = (at: Vec2): [number, number] => [width / 2 + at[0] * unit, height / 2 - at[1] * unit];
        const ink = (style: string, widthPx: number | null) => {
            if (widthPx === null) {
                c.fillStyle = style;
                c.fill();
            } else {
                c.strokeStyle = style;
                c.lineWidth = widthPx * ratio;
                c.stroke();
            }
        };
        const line = (a: Vec3, b: Vec3, style: string, widthPx = 1) => {
            const [pa, pb] = [project(a), project(b)];
            if (!pa || !pb) return;
            c.beginPath();
            c.moveTo(...toCanvas(pa.at));
            c.lineTo(...toCanvas(pb.at));
            ink(style, widthPx);
        };
        // Circles of one style go in one path, inked by one call: the view has some 1,400, and a call
        // each cost more than their pixels. Inside a path overlaps do not add up, which changes only the
        // pixels where two outlines cross or two dots touch.
        const circles = (shapes: Circle[], style: string, filled = false) => {
            c.beginPath();
            for (const { centre, r } of shapes) {
                const q = project(centre);
                if (!q) continue;
                const [x, y] = toCanvas(q.at);
                const radius = Math.max(projectedRadius(r, q.depth) * unit, 0.5);
                c.moveTo(x + radius, y);
                c.arc(x, y, radius, 0, 2 * Math.PI);
            }
            ink(style, filled ? null : 1);
        };
        c.fillStyle = '#07090c';
        c.fillRect(0, 0, width, height);
        const lines = sceneLines();
        lines.slice(0, 14).forEach(([a, b]) => line(a, b, INK.scene));
        lines.slice(14).forEach(([a, b]) => line(a, b, INK.box, 1.5));
        const sphere = [{ centre: LOOK.sphere.centre, r: LOOK.sphere.radius }];
        circles(sphere, INK.sphereFill, true);
        circles(sphere, INK.sphere);
        const view = frustum(orbit, aspect);
        for (const corner of view.corners) line(view.eye, corner, INK.camera);
        view.corners.forEach((corner, i) => line(corner, view.corners[(i + 1) % 4], INK.camera, 1.5));
        this.drawRays(sparseGrid(aspect).map((uv) => rayPath(orbit, uv)), line, circles, false);
        this.drawRays([rayPath(orbit, picked)], line, circles, true);
        circles([{ centre: view.eye, r: 0.06 }], INK.camera, true);
        c.fillStyle = INK.label;
        c.font = `${12 * ratio}px system-ui, sans-serif`;
        c.fillText('outside view: the camera, its frustum and its rays', 8 * ratio, 18 * ratio);
    }

    private drawRays(paths: RayPath[], line: (a: Vec3, b: Vec3, style: string, w?: number) => void,
        circles: (shapes: Circle[], style: string, filled?: boolean) => void, picked: boolean): void {
        for (const path of paths) line(path.eye, rayEnd(path), picked ? INK.picked : INK.ray, picked ? 2 : 1);
        const samples = paths.flatMap((path) => path.samples.map(({ t, d }) => ({ centre: along(path.eye, path.rd, t), d })));
        circles(samples.map(({ centre, d }) => ({ centre, r: d })), picked ? INK.spheres : INK.faintSpheres);
        circles(samples.map(({ centre }) => ({ centre, r: 0.015 })), picked ? INK.picked : INK.ray, true);
        const hits = paths.filter((path) => path.march.status === 'hit');
        circles(hits.map((path) => ({ centre: rayEnd(path), r: picked ? 0.06 : 0.035 })), picked ? INK.picked : INK.ray, true);
    }

    private keyDown(event: KeyboardEvent): void {
        const move = ({ ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] } as Record<string, Vec2>)[event.key];
        if (!move) return;
        event.preventDefault();
        const step = event.shiftKey ? 0.25 : 0.05;
        this.movePicked([move[0] * step, move[1] * step]);
    }
}
