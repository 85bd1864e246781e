// The one ray the stepper and first light share on a page: it lives in a slice plane (in that
// plane's 2D coordinates); first light's camera stands at its start and looks along it, unless the
// reader picked a pixel of first light, whose ray the stepper then shows in the plane through it.
import { type Vec2, type Vec3 } from '../../lib/vec.ts';
import { HORIZONTAL_SLICE, type SlicePlane, planeCoordinates, planeDirection, planePoint, planeThroughRay } from '../../lib/scenes/blob.ts';
import { type Camera, cameraRay, cameraRight } from '../../lib/scenes/first-light.ts';
import { type PlaneRay, STEPPER, rayDirection2 } from '../../lib/scenes/sphere-stepper.ts';

/** What subscribers are told: where the ray is, and which side changed it. */
export type RayChange = { source: 'stepper' | 'first-light' };

export type PickedPixel = { camera: Camera; uv: Vec2 };

export class SharedRay {
    private planeNow: SlicePlane = HORIZONTAL_SLICE;
    private rayNow: PlaneRay;
    private picked: PickedPixel | null = null;
    private readonly listeners = new Set<(change: RayChange) => void>();

    constructor(ray: PlaneRay) {
        this.rayNow = ray;
    }

    get plane(): SlicePlane {
        return this.planeNow;
    }

    get ray(): PlaneRay {
        return this.rayNow;
    }

    get pickedPixel(): PickedPixel | null {
        return this.picked;
    }

    /** The ray in 3D: from the plane point of its start along its in-plane direction. */
    get ray3(): { ro: Vec3; rd: Vec3 } {
        return { ro: planePoint(this.planeNow, this.rayNow.origin), rd: planeDirection(this.planeNow, rayDirection2(this.rayNow.angle)) };
    }

    /** First light's camera: the picked pixel's camera, or one standing on the ray and looking along it. */
    get camera(): Camera {
        if (this.picked) return this.picked.camera;
        const { ro, rd } = this.ray3;
        return { eye: ro, forward: rd };
    }

    subscribe(listener: (change: RayChange) => void): () => void {
        this.listeners.add(listener);
        return () => this.listeners.delete(listener);
    }

    /** The stepper moved or turned the ray within its plane: the camera follows it again. */
    moveRay(ray: PlaneRay): void {
        this.rayNow = ray;
        this.picked = null;
        this.notify('stepper');
    }

    /** Back to the camera's horizontal plane, keeping the ray's 2D start and angle. */
    levelPlane(ray: PlaneRay): void {
        this.planeNow = HORIZONTAL_SLICE;
        this.moveRay(ray);
    }

    /** First light's pixel at uv: the stepper now shows its ray, in the plane through it and the camera's right vector. */
    pickPixel(uv: Vec2): void {
        const camera = this.camera;
        const rd = cameraRay(camera, uv);
        const plane = planeThroughRay(camera.eye, rd, cameraRight(camera));
        const direction = planeCoordinates({ ...plane, origin: [0, 0, 0] }, rd);
        this.planeNow = plane;
        this.rayNow = { origin: planeCoordinates(plane, camera.eye), angle: Math.atan2(direction[1], direction[0]) };
        this.picked = { camera, uv };
        this.notify('first-light');
    }

    private notify(source: RayChange['source']): void {
        for (const listener of this.listeners) listener({ source });
    }
}

const rays = new WeakMap<Document, SharedRay>();

/** The page's shared ray, created on first use with the stepper's default ray. */
export function sharedRayOf(document: Document): SharedRay {
    let ray = rays.get(document);
    if (!ray) rays.set(document, (ray = new SharedRay(STEPPER.defaultRay)));
    return ray;
}
