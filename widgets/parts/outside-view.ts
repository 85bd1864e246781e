// The look-at camera's outside view: the scene seen by a fixed observer, with the camera, its frustum
// and a sparse grid of its rays marching, sphere by sphere, to where they land; the highlighted
// pixel's ray drawn bright. The GPU draws it as a list of shapes (widgets/parts/gl-shapes.ts), a 2D
// canvas without WebGL2. Arrow keys on it move the highlighted pixel.
import { LOOK, type Orbit, type RayPath, orbitEye, rayPath } from '../../lib/scenes/look-at-camera.ts';
import { type Projected, frustum, projectInto, projectedRadius, rayEnd, sceneLines, sparseGrid } from '../../lib/scenes/outside-view.ts';
import type { Vec2, Vec3 } from '../../lib/vec.ts';
import { cpuContext } from './cpu-canvas.ts';
import { element } from './figure.ts';
import { drawingBufferSize } from './input.ts';
import { GLShapes } from './gl-shapes.ts';
import { type Ink, ShapeList, paintShapes } from './shapes.ts';

const INK = {
    background: [7, 9, 12, 1], scene: [200, 210, 225, 0.35], sphere: [242, 150, 90, 0.9], sphereFill: [242, 150, 90, 0.3], box: [110, 165, 240, 0.9],
    camera: [255, 255, 255, 1], ray: [120, 220, 160, 0.55], picked: [125, 255, 168, 1], spheres: [125, 255, 168, 0.4], faintSpheres: [120, 220, 160, 0.07],
} satisfies Record<string, Ink>;

/** What the view shows: the camera, the picture's width / height, the highlighted pixel's screen point, and whether the camera moves. */
type View = { orbit: Orbit; aspect: number; picked: Vec2; moving: boolean };

/** The scene's lines and spheres as shapes in the pixels of a canvas of this size, written into a list. */
class ViewShapes {
    private readonly unit: number;
    private readonly at: Projected = { x: 0, y: 0, depth: 0 }; // each projection's, overwritten by the next
    private readonly end: Projected = { x: 0, y: 0, depth: 0 };

    constructor(readonly list: ShapeList, private readonly width: number, private readonly height: number, private readonly ratio: number) {
        this.unit = Math.min(width, height) / 2;
        list.clear();
    }

    line(a: Vec3, b: Vec3, ink: Ink, widthPx = 1): void {
        const pa = this.at, pb = this.end;
        if (projectInto(a[0], a[1], a[2], pa) && projectInto(b[0], b[1], b[2], pb)) {
            this.list.line(this.canvasX(pa), this.canvasY(pa), this.canvasX(pb), this.canvasY(pb), widthPx * this.ratio, ink);
        }
    }

    /** Spheres of radius r at their centres, as the filled discs or the outlines they project to. */
    spheres(spheres: { centre: Vec3; r: number }[], ink: Ink, filled = false): void {
        for (const { centre, r } of spheres) {
            if (projectInto(centre[0], centre[1], centre[2], this.at)) this.circle(this.at, projectedRadius(r, this.at.depth), ink, filled);
        }
    }

    /** The rays' lines, their samples' spheres (unless left out), their samples' dots, and where they land. */
    rays(paths: RayPath[], picked: boolean, withSpheres = true): void {
        for (const path of paths) this.line(path.eye, rayEnd(path), picked ? INK.picked : INK.ray, picked ? 2 : 1);
        if (withSpheres) this.samples(paths, (d) => d, picked ? INK.spheres : INK.faintSpheres, false);
        this.samples(paths, () => 0.015, picked ? INK.picked : INK.ray, true);
        const hits = paths.filter((path) => path.march.status === 'hit');
        this.spheres(hits.map((path) => ({ centre: rayEnd(path), r: picked ? 0.06 : 0.035 })), picked ? INK.picked : INK.ray, true);
    }

    /** A circle at every sample of the rays, of a radius given by the sample's distance. */
    private samples(paths: RayPath[], radius: (d: number) => number, ink: Ink, filled: boolean): void {
        const at = this.at;
        for (const { eye, rd, samples } of paths) {
            for (const { t, d } of samples) {
                if (projectInto(eye[0] + t * rd[0], eye[1] + t * rd[1], eye[2] + t * rd[2], at)) this.circle(at, projectedRadius(radius(d), at.depth), ink, filled);
            }
        }
    }

    /** A disc or an outline at a projected point, its radius given on the view's screen (shorter side spanning [−1, 1]). */
    private circle(at: Projected, screenRadius: number, ink: Ink, filled: boolean): void {
        const x = this.canvasX(at), y = this.canvasY(at), r = Math.max(screenRadius * this.unit, 0.5);
        if (!this.touchesCanvas(x, y, r, filled)) return;
        if (filled) this.list.disc(x, y, r, ink);
        else this.list.circle(x, y, r, this.ratio, ink);
    }

    // A circle that misses the canvas, or (outlined) holds all of it, shows nothing: at the default
    // camera 57 of the grid rays' 295 spheres, some of whose quads would cover the whole view.
    private touchesCanvas(x: number, y: number, radius: number, filled: boolean): boolean {
        const margin = 1; // px: the antialiased edge
        const halfWidth = this.width / 2, halfHeight = this.height / 2;
        const dx = Math.abs(x - halfWidth), dy = Math.abs(y - halfHeight); // from the canvas's centre
        const nearest = Math.hypot(Math.max(0, dx - halfWidth), Math.max(0, dy - halfHeight));
        if (nearest > radius + margin) return false;
        const farthest = Math.hypot(dx + halfWidth, dy + halfHeight);
        return filled || farthest > radius - margin;
    }

    private canvasX(at: Projected): number {
        return this.width / 2 + at.x * this.unit;
    }

    private canvasY(at: Projected): number {
        return this.height / 2 - at.y * this.unit;
    }
}

/** The scene as the observer sees it, whatever the camera: the ground's grid, the box and the sphere. */
function sceneShapes(view: ViewShapes): ShapeList {
    const lines = sceneLines();
    lines.slice(0, 14).forEach(([a, b]) => view.line(a, b, INK.scene));
    lines.slice(14).forEach(([a, b]) => view.line(a, b, INK.box, 1.5));
    const sphere = [{ centre: LOOK.sphere.centre, r: LOOK.sphere.radius }];
    view.spheres(sphere, INK.sphereFill, true);
    view.spheres(sphere, INK.sphere);
    return view.list;
}

export class OutsideView {
    readonly canvas = element('canvas', 'outside-view');
    private readonly gpu: GLShapes;
    private fallback: CanvasRenderingContext2D | null = null;
    // The lists the view paints, each made again only when what it shows changed.
    private readonly sceneList = new ShapeList();
    private readonly viewList = new ShapeList();
    // What the view painted last and for which view and canvas, so that it can be painted again as it was.
    private painted: { scene: () => ShapeList; ratio: number; key: string } | null = null;

    /** `redraw` asks the widget for a frame: the view's context is new, restored or resized. */
    constructor(figure: HTMLElement, stage: HTMLElement, private readonly movePicked: (step: Vec2) => void, redraw: () => void) {
        this.canvas.tabIndex = 0;
        this.canvas.setAttribute('role', 'img');
        this.canvas.setAttribute('aria-label', 'The scene from outside: the camera, its frustum and its rays; the arrow keys move the highlighted pixel');
        this.canvas.addEventListener('keydown', (event) => this.keyDown(event));
        stage.append(this.canvas, element('span', 'outside-label', 'outside view: the camera, its frustum and its rays'));
        this.gpu = new GLShapes(figure, this.canvas, { redraw, missing: () => this.paintWithoutWebGL2() });
    }

    /**
     * Paints the view for this camera. A moving camera's view leaves out the grid rays' spheres, which
     * at rest are most of its shapes and most of its pixels.
     */
    draw(orbit: Orbit, aspect: number, picked: Vec2, moving = false): void {
        const [width, height] = drawingBufferSize(this.canvas);
        if (this.canvas.width !== width || this.canvas.height !== height) [this.canvas.width, this.canvas.height] = [width, height];
        const ratio = window.devicePixelRatio || 1;
        // A frame that changed nothing here (another knob, a rest at the same view) paints the same shapes: made once, they are kept.
        const key = JSON.stringify([orbit, aspect, picked, moving, width, height, ratio]);
        if (this.painted?.key !== key) {
            this.shapes({ orbit, aspect, picked, moving }, new ViewShapes(this.viewList, width, height, ratio));
            this.painted = { scene: () => sceneShapes(new ViewShapes(this.sceneList, width, height, ratio)), ratio, key };
        }
        this.repaint();
    }

    /** Paints again what the view last painted, without making its shapes again. */
    repaint(): void {
        if (!this.painted) return;
        const { scene, ratio } = this.painted;
        if (this.fallback) paintShapes(this.fallback, [scene(), this.viewList], INK.background);
        else this.gpu.paint({ key: String(ratio), shapes: scene }, this.viewList, INK.background);
    }

    /** The view's pixels as last painted, RGBA rows top-down (painted again, so that they are there to read). */
    pixels(): { width: number; height: number; data: Uint8ClampedArray } | null {
        this.repaint();
        const { width, height } = this.canvas;
        const data = this.fallback ? this.fallback.getImageData(0, 0, width, height).data : this.gpu.pixels();
        return data && { width, height, data };
    }

    private paintWithoutWebGL2(): void {
        this.fallback = cpuContext(this.canvas);
        this.repaint();
    }

    /** Over the scene: the camera's frustum, its sparse grid of rays (with their spheres at rest), the highlighted ray and the camera. */
    private shapes({ orbit, aspect, picked, moving }: View, view: ViewShapes): void {
        const { eye, corners } = frustum(orbit, aspect);
        for (const corner of corners) view.line(eye, corner, INK.camera);
        corners.forEach((corner, i) => view.line(corner, corners[(i + 1) % 4], INK.camera, 1.5));
        view.rays(sparseGrid(aspect).map((uv) => rayPath(orbit, uv)), false, !moving);
        view.rays([rayPath(orbit, picked)], true);
        view.spheres([{ centre: orbitEye(orbit), r: 0.06 }], INK.camera, true);
    }

    private keyDown(event: KeyboardEvent): void {
        const move = ({ ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] } as Record<string, Vec2>)[event.key];
        if (!move) return;
        event.preventDefault();
        const step = event.shiftKey ? 0.25 : 0.05;
        this.movePicked([move[0] * step, move[1] * step]);
    }
}
