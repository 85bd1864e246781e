// The look-at camera's outside view: the scene seen by a fixed observer on a 2D canvas, with the
// camera, its frustum and a sparse grid of its rays marching, sphere by sphere, to where they land;
// the highlighted pixel's ray drawn bright. Arrow keys on it move the highlighted pixel.
import { LOOK, type Orbit, type RayPath, orbitEye, rayPath } from '../../lib/scenes/look-at-camera.ts';
import { frustum, project, projectedRadius, rayEnd, sceneLines, sparseGrid } from '../../lib/scenes/outside-view.ts';
import type { Vec2, Vec3 } from '../../lib/vec.ts';
import { along } from '../../lib/vec.ts';
import { cpuContext } from './cpu-canvas.ts';
import { element } from './figure.ts';
import { drawingBufferSize } from './input.ts';
import { sameNumbers } from './same-numbers.ts';

const INK = { scene: 'rgba(200, 210, 225, 0.35)', sphere: 'rgba(242, 150, 90, 0.9)', sphereFill: 'rgba(242, 150, 90, 0.3)', box: 'rgba(110, 165, 240, 0.9)',
    camera: '#ffffff', ray: 'rgba(120, 220, 160, 0.55)', picked: '#7dffa8', spheres: 'rgba(125, 255, 168, 0.4)', faintSpheres: 'rgba(120, 220, 160, 0.07)', label: 'rgba(200, 210, 225, 0.7)' };

/** A sphere in the scene, drawn as the circle it projects to. */
type Circle = { centre: Vec3; r: number };

/** Lines and circles of the scene inked on a 2D context of the view's size. */
class Inker {
    private readonly unit: number;

    constructor(readonly c: CanvasRenderingContext2D, private readonly width: number, private readonly height: number, private readonly ratio: number) {
        this.unit = Math.min(width, height) / 2;
    }

    line(a: Vec3, b: Vec3, style: string, widthPx = 1): void {
        const [pa, pb] = [project(a), project(b)];
        if (!pa || !pb) return;
        this.c.beginPath();
        this.c.moveTo(...this.toCanvas(pa.at));
        this.c.lineTo(...this.toCanvas(pb.at));
        this.ink(style, widthPx);
    }

    // Circles of one style go in one path, inked by one call: the view has some 1,400, and a call
    // each cost more than their pixels. Inside a path overlaps do not add up, which changes only the
    // pixels where two outlines cross or two dots touch.
    circles(shapes: Circle[], style: string, filled = false): void {
        this.c.beginPath();
        for (const { centre, r } of shapes) {
            const q = project(centre);
            if (!q) continue;
            const [x, y] = this.toCanvas(q.at);
            const radius = Math.max(projectedRadius(r, q.depth) * this.unit, 0.5);
            if (!this.touchesCanvas(x, y, radius, filled)) continue;
            this.c.moveTo(x + radius, y);
            this.c.arc(x, y, radius, 0, 2 * Math.PI);
        }
        this.ink(style, filled ? null : 1);
    }

    /** A ray's line, its samples' spheres (unless left out) and dots, and where it lands. */
    rays(paths: RayPath[], picked: boolean, spheres = true): void {
        for (const path of paths) this.line(path.eye, rayEnd(path), picked ? INK.picked : INK.ray, picked ? 2 : 1);
        const samples = paths.flatMap((path) => path.samples.map(({ t, d }) => ({ centre: along(path.eye, path.rd, t), d })));
        if (spheres) this.circles(samples.map(({ centre, d }) => ({ centre, r: d })), picked ? INK.spheres : INK.faintSpheres);
        this.circles(samples.map(({ centre }) => ({ centre, r: 0.015 })), picked ? INK.picked : INK.ray, true);
        const hits = paths.filter((path) => path.march.status === 'hit');
        this.circles(hits.map((path) => ({ centre: rayEnd(path), r: picked ? 0.06 : 0.035 })), picked ? INK.picked : INK.ray, true);
    }

    // Rastering an outline costs its length even where it falls outside the canvas: a circle that
    // misses the canvas, or (outlined) holds all of it, is left out: at the default camera 57 of the grid rays' 295 spheres.
    private touchesCanvas(x: number, y: number, radius: number, filled: boolean): boolean {
        const margin = 1; // px: the antialiased edge
        const [halfWidth, halfHeight] = [this.width / 2, this.height / 2];
        const [dx, dy] = [Math.abs(x - halfWidth), Math.abs(y - halfHeight)]; // from the canvas's centre
        const nearest = Math.hypot(Math.max(0, dx - halfWidth), Math.max(0, dy - halfHeight));
        if (nearest > radius + margin) return false;
        const farthest = Math.hypot(dx + halfWidth, dy + halfHeight);
        return filled || farthest > radius - margin;
    }

    private toCanvas(at: Vec2): [number, number] {
        return [this.width / 2 + at[0] * this.unit, this.height / 2 - at[1] * this.unit];
    }

    private ink(style: string, widthPx: number | null): void {
        if (widthPx === null) {
            this.c.fillStyle = style;
            this.c.fill();
        } else {
            this.c.strokeStyle = style;
            this.c.lineWidth = widthPx * this.ratio;
            this.c.stroke();
        }
    }
}

export class OutsideView {
    readonly canvas = element('canvas', 'outside-view');
    private readonly context: CanvasRenderingContext2D | null;
    // What the camera alone decides (the scene, the frustum, the grid's rays), painted apart: pointing
    // at another pixel repaints only the picked ray over it (0.3 ms, not 1.3).
    private readonly cameraLayer = document.createElement('canvas');
    private readonly cameraContext = cpuContext(this.cameraLayer);
    private cameraShown: number[] = [];
    private shown: number[] = [];

    constructor(stage: HTMLElement, private readonly movePicked: (step: Vec2) => void) {
        this.canvas.tabIndex = 0;
        this.canvas.setAttribute('role', 'img');
        this.canvas.setAttribute('aria-label', 'The scene from outside: the camera, its frustum and its rays; the arrow keys move the highlighted pixel');
        this.canvas.addEventListener('keydown', (event) => this.keyDown(event));
        stage.append(this.canvas);
        this.context = cpuContext(this.canvas);
    }

    /**
     * Repaints for this camera, if anything it shows changed; aspect is the picture's width / height,
     * picked the highlighted pixel's screen point. A moving camera's view leaves out the grid rays'
     * spheres, most of its cost (a camera change took 1.4 ms against 3.2 in a tight loop on llvmpipe,
     * mostly rastering their outlines); the view at rest has them.
     */
    draw(orbit: Orbit, aspect: number, picked: Vec2, moving = false): void {
        const [c, layer] = [this.context, this.cameraContext];
        if (!c || !layer) return;
        const ratio = window.devicePixelRatio || 1;
        const [width, height] = drawingBufferSize(this.canvas);
        const camera = [orbit.azimuth, orbit.elevation, orbit.focal, aspect, width, height, ratio, Number(moving)];
        const shows = [...camera, ...picked];
        if (sameNumbers(shows, this.shown)) return;
        this.shown = shows;
        for (const canvas of [this.canvas, this.cameraLayer]) {
            if (canvas.width !== width || canvas.height !== height) [canvas.width, canvas.height] = [width, height];
        }
        if (!sameNumbers(camera, this.cameraShown)) {
            this.cameraShown = camera;
            this.paintCamera(new Inker(layer, width, height, ratio), orbit, aspect, !moving);
        }
        c.drawImage(this.cameraLayer, 0, 0);
        const ink = new Inker(c, width, height, ratio);
        ink.rays([rayPath(orbit, picked)], true);
        ink.circles([{ centre: orbitEye(orbit), r: 0.06 }], INK.camera, true);
        c.fillStyle = INK.label;
        c.font = `${12 * ratio}px system-ui, sans-serif`;
        c.fillText('outside view: the camera, its frustum and its rays', 8 * ratio, 18 * ratio);
    }

    /** The opaque background, the scene, the camera's frustum and its sparse grid of rays, with or without their spheres. */
    private paintCamera(ink: Inker, orbit: Orbit, aspect: number, spheres: boolean): void {
        ink.c.fillStyle = '#07090c';
        ink.c.fillRect(0, 0, ink.c.canvas.width, ink.c.canvas.height);
        const lines = sceneLines();
        lines.slice(0, 14).forEach(([a, b]) => ink.line(a, b, INK.scene));
        lines.slice(14).forEach(([a, b]) => ink.line(a, b, INK.box, 1.5));
        const sphere = [{ centre: LOOK.sphere.centre, r: LOOK.sphere.radius }];
        ink.circles(sphere, INK.sphereFill, true);
        ink.circles(sphere, INK.sphere);
        const view = frustum(orbit, aspect);
        for (const corner of view.corners) ink.line(view.eye, corner, INK.camera);
        view.corners.forEach((corner, i) => ink.line(corner, view.corners[(i + 1) % 4], INK.camera, 1.5));
        ink.rays(sparseGrid(aspect).map((uv) => rayPath(orbit, uv)), false, spheres);
    }

    private keyDown(event: KeyboardEvent): void {
        const move = ({ ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] } as Record<string, Vec2>)[event.key];
        if (!move) return;
        event.preventDefault();
        const step = event.shiftKey ? 0.25 : 0.05;
        this.movePicked([move[0] * step, move[1] * step]);
    }
}
