// Twin of shaders/scenes/field-slicer.frag: the same field, camera and panel layout in float64, so
// tests can say what every pixel of the slicer must be.
import { pinholeRay } from '../camera.ts';
import { sdSphere } from '../sdf.ts';
import { type MarchOptions, raymarch } from '../march.ts';
import { type Rgb, distanceColor } from '../color.ts';
import { type Vec2, type Vec3, along } from '../vec.ts';
import type { Schema } from '../state.ts';
import { formatFixed } from '../format.ts';

export const SLICER = {
    radius: 0.7,
    eye: [3.22, 2.1, 4.34] as Vec3,
    focal: 2.7,
    sliceHalfSize: 1.2,
    march: { maxSteps: 64, epsilon: 1e-3, far: 10 } satisfies MarchOptions,
};

/** The view's field: the sphere with everything in front of the plane z = sliceZ removed. */
export function slicerViewMap(sliceZ: number): (p: Vec3) => number {
    return (p) => Math.max(sdSphere(p, SLICER.radius), p[2] - sliceZ);
}

export type SlicerPixel =
    | { panel: 'view'; ro: Vec3; rd: Vec3; pixel: number }
    | { panel: 'slice'; p: Vec3; pixel: number };

/** What the pixel whose centre is `fragCoord` (GL convention, y up) shows. */
export function slicerPixel(fragCoord: Vec2, resolution: Vec2, sliceZ: number): SlicerPixel {
    const wide = resolution[0] >= 1.5 * resolution[1];
    const size: Vec2 = wide ? [0.5 * resolution[0], resolution[1]] : [resolution[0], 0.5 * resolution[1]];
    const inView = wide ? fragCoord[0] < size[0] : fragCoord[1] >= size[1];
    const origin: Vec2 = inView ? [0, wide ? 0 : size[1]] : [wide ? size[0] : 0, 0];
    const shorter = Math.min(size[0], size[1]);
    const uv: Vec2 = [(2 * (fragCoord[0] - origin[0]) - size[0]) / shorter, (2 * (fragCoord[1] - origin[1]) - size[1]) / shorter];
    const pixel = 2 / shorter;
    if (inView) {
        const forward: Vec3 = [-SLICER.eye[0], -SLICER.eye[1], -SLICER.eye[2]];
        return { panel: 'view', ro: SLICER.eye, rd: pinholeRay(forward, uv, SLICER.focal), pixel };
    }
    return { panel: 'slice', p: [uv[0] * SLICER.sliceHalfSize, uv[1] * SLICER.sliceHalfSize, sliceZ], pixel };
}

/** The slice through z is a circle of this radius, or empty (null) past the poles. */
export function sliceRadius(sliceZ: number): number | null {
    const squared = SLICER.radius ** 2 - sliceZ ** 2;
    return squared >= 0 ? Math.sqrt(squared) : null;
}

/** The still picture shown without WebGL2: the slice as drawn, and the cut sphere's silhouette without the plane. */
export function slicerStillColor(fragCoord: Vec2, resolution: Vec2, sliceZ: number): Rgb {
    const pixel = slicerPixel(fragCoord, resolution, sliceZ);
    if (pixel.panel === 'slice') return distanceColor(sdSphere(pixel.p, SLICER.radius), pixel.pixel * SLICER.sliceHalfSize);
    const march = raymarch(slicerViewMap(sliceZ), pixel.ro, pixel.rd, SLICER.march);
    if (march.status !== 'hit') return [0.055, 0.063, 0.082];
    const p = along(pixel.ro, pixel.rd, march.t);
    const footprint = (pixel.pixel * march.t) / SLICER.focal;
    return p[2] > sliceZ - footprint ? distanceColor(sdSphere(p, SLICER.radius), footprint) : [0.45, 0.5, 0.6];
}

export const SLICER_SCHEMA = {
    sliceZ: {
        kind: 'number', min: -1, max: 1, default: 0.3,
        label: 'plane z', description: 'height of the slicing plane along z', step: 0.01, format: formatFixed(2),
    },
} satisfies Schema;
