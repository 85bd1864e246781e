// The one ray the stepper and first light share on a page: it lives in a slice plane (in that
// plane's 2D coordinates); first light's camera stands at its start and looks along it, unless the
// reader picked a pixel of first light, whose ray the stepper then shows in the plane through it.
// Both march one field with one set of knobs: either figure's controls turn the shared values.
import { type Vec2, type Vec3 } from '../../lib/vec.ts';
import type { MarchOptions } from '../../lib/march.ts';
import { type FieldMode, HORIZONTAL_SLICE, type SlicePlane, planeCoordinates, planeDirection, planePoint, planeThroughRay } from '../../lib/scenes/blob.ts';
import { type Camera, cameraRay, cameraRight } from '../../lib/scenes/first-light.ts';
import type { Schema } from '../../lib/state.ts';
import { readPermalink } from './actions.ts';
import { type PlaneRay, STEPPER, VIEW_KEYS, type VIEW_SCHEMA, rayDirection2 } from '../../lib/scenes/sphere-stepper.ts';
import type { StateOf } from '../../lib/state.ts';

/** What subscribers are told: what changed (the ray or the knobs), and which side changed it. */
export type RayChange = { source: 'stepper' | 'first-light'; what: 'ray' | 'knobs' };

/** The field and the march knobs, as both figures' states hold them. */
export type SharedKnobs = MarchOptions & { field: FieldMode };

export function knobsOf(state: SharedKnobs): SharedKnobs {
    return { field: state.field, maxSteps: state.maxSteps, epsilon: state.epsilon, far: state.far };
}

export type PickedPixel = { camera: Camera; uv: Vec2 };

/** The shared ray as a permalink holds it (VIEW_SCHEMA). */
export type SharedView = StateOf<typeof VIEW_SCHEMA>;

export class SharedRay {
    private planeNow: SlicePlane = HORIZONTAL_SLICE;
    private rayNow: PlaneRay;
    private picked: PickedPixel | null = null;
    /** The pick that tilted the slice, kept after the stepper moves the ray away from it. */
    private tiltedBy: PickedPixel | null = null;
    private knobsNow: SharedKnobs | null = null;
    private joined = false;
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

    /** What a permalink needs to restore the ray, the slice and the picked pixel exactly. */
    get view(): SharedView {
        const pick = this.tiltedBy;
        const [x, y, z] = pick?.camera.eye ?? [0, 0, 0];
        const [fx, fy, fz] = pick?.camera.forward ?? [1, 0, 0];
        return {
            originX: this.rayNow.origin[0], originY: this.rayNow.origin[1], angle: this.rayNow.angle,
            pick: this.picked ? 'shown' : pick ? 'moved' : 'none',
            pickEyeX: x, pickEyeY: y, pickEyeZ: z,
            pickYaw: Math.atan2(fz, fx), pickPitch: Math.asin(fy / Math.hypot(fx, fy, fz)),
            pickU: pick?.uv[0] ?? 0, pickV: pick?.uv[1] ?? 0,
        };
    }

    /** A figure joins with its view: the first to join sets it, a later one takes it, unless its permalink set its own. */
    joinView(own: SharedView, fromLink: boolean, source: RayChange['source']): SharedView {
        if (fromLink || !this.joined) this.restore(own, source);
        this.joined = true;
        return this.view;
    }

    /** Puts back a view a permalink held: the pick (from its camera), then the ray if it moved since. */
    restore(view: SharedView, source: RayChange['source']): void {
        this.planeNow = HORIZONTAL_SLICE;
        this.picked = this.tiltedBy = null;
        if (view.pick !== 'none') {
            const forward: Vec3 = [Math.cos(view.pickPitch) * Math.cos(view.pickYaw), Math.sin(view.pickPitch), Math.cos(view.pickPitch) * Math.sin(view.pickYaw)];
            this.pickFrom({ eye: [view.pickEyeX, view.pickEyeY, view.pickEyeZ], forward }, [view.pickU, view.pickV]);
        }
        if (view.pick !== 'shown') {
            this.rayNow = { origin: [view.originX, view.originY], angle: view.angle };
            this.picked = null;
        }
        this.notify(source, 'ray');
    }

    get knobs(): SharedKnobs | null {
        return this.knobsNow;
    }

    /**
     * A figure joins with its own knobs: the first to join sets them, a later one takes them, unless
     * its permalink set its own (then the page follows the link). Returns the knobs to start from.
     */
    joinKnobs(own: SharedKnobs, fromLink: boolean, source: RayChange['source']): SharedKnobs {
        if (fromLink || !this.knobsNow) this.setKnobs(own, source);
        return this.knobsNow ?? own;
    }

    /** One figure's knobs changed: the other follows (nothing happens when they already agree). */
    setKnobs(knobs: SharedKnobs, source: RayChange['source']): void {
        const now = this.knobsNow;
        if (now && now.field === knobs.field && now.maxSteps === knobs.maxSteps && now.epsilon === knobs.epsilon && now.far === knobs.far) return;
        this.knobsNow = knobsOf(knobs);
        this.notify(source, 'knobs');
    }

    subscribe(listener: (change: RayChange) => void): () => void {
        this.listeners.add(listener);
        return () => this.listeners.delete(listener);
    }

    /** The stepper moved or turned the ray within its plane: the camera follows it again. */
    moveRay(ray: PlaneRay): void {
        this.rayNow = ray;
        this.picked = null;
        this.notify('stepper', 'ray');
    }

    /** Back to the camera's horizontal plane, keeping the ray's 2D start and angle. */
    levelPlane(ray: PlaneRay): void {
        this.planeNow = HORIZONTAL_SLICE;
        this.tiltedBy = null;
        this.moveRay(ray);
    }

    /** First light's pixel at uv: the stepper now shows its ray, in the plane through it and the camera's right vector. */
    pickPixel(uv: Vec2): void {
        this.pickFrom(this.camera, uv);
        this.notify('first-light', 'ray');
    }

    private pickFrom(camera: Camera, uv: Vec2): void {
        const rd = cameraRay(camera, uv);
        const plane = planeThroughRay(camera.eye, rd, cameraRight(camera));
        const direction = planeCoordinates({ ...plane, origin: [0, 0, 0] }, rd);
        this.planeNow = plane;
        this.rayNow = { origin: planeCoordinates(plane, camera.eye), angle: Math.atan2(direction[1], direction[0]) };
        this.picked = this.tiltedBy = { camera, uv };
    }

    private notify(source: RayChange['source'], what: RayChange['what']): void {
        for (const listener of this.listeners) listener({ source, what });
    }
}

export function viewOf(state: SharedView): SharedView {
    return Object.fromEntries(VIEW_KEYS.map((key) => [key, state[key]])) as SharedView;
}

const KNOB_KEYS = ['field', 'maxSteps', 'epsilon', 'far'];

/** Whether the page's permalink set any of this figure's shared knobs, or any of the shared view. */
export function linkSets(figure: HTMLElement, schema: Schema, what: 'knobs' | 'view'): boolean {
    const linked = readPermalink(figure, schema);
    return (what === 'knobs' ? KNOB_KEYS : VIEW_KEYS).some((key) => key in linked);
}

const rays = new WeakMap<Document, SharedRay>();

/** The page's shared ray, created on first use with the stepper's default ray. */
export function sharedRayOf(document: Document): SharedRay {
    let ray = rays.get(document);
    if (!ray) rays.set(document, (ray = new SharedRay(STEPPER.defaultRay)));
    return ray;
}
