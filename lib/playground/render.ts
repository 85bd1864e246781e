// Twin of shaders/playground/render.glsl: the playground's picture of a field in float64, pixel by
// pixel (the still without WebGL2, and the reference its GPU picture is checked against).
import { pinholeRay } from '../camera.ts';
import { type Rgb, mixRgb, smoothstep } from '../color.ts';
import { ambientOcclusion, calcNormal, softShadow } from '../light.ts';
import { type MarchOptions, raymarch } from '../march.ts';
import { type Vec2, type Vec3, add, along, dot, normalize, scale, sub } from '../vec.ts';

const FOCAL = 1.8;
const SUN = normalize<Vec3>([-0.5, 0.8, 0.35]);
const ALBEDO: Rgb = [0.72, 0.66, 0.58];

function sky(rd: Vec3): Rgb {
    return mixRgb([0.16, 0.17, 0.2], [0.05, 0.07, 0.12], smoothstep(-0.2, 0.6, rd[1]));
}

export function playgroundRay(fragCoord: Vec2, resolution: Vec2, eye: Vec3, target: Vec3): Vec3 {
    const shorter = Math.min(...resolution);
    return pinholeRay(sub(target, eye), [(2 * fragCoord[0] - resolution[0]) / shorter, (2 * fragCoord[1] - resolution[1]) / shorter], FOCAL);
}

export function playgroundPixel(map: (p: Vec3) => number, fragCoord: Vec2, resolution: Vec2, eye: Vec3, target: Vec3, march: MarchOptions): Rgb {
    const rd = playgroundRay(fragCoord, resolution, eye, target);
    const background = sky(rd);
    const m = raymarch(map, eye, rd, march);
    let color = background;
    if (m.status === 'hit') {
        const p = along(eye, rd, m.t);
        const n = calcNormal(map, p, m.t);
        const lifted = add(p, scale(n, 2e-3 * (1 + m.t)));
        let sun = Math.max(dot(n, SUN), 0);
        if (sun > 0) sun *= softShadow(map, lifted, SUN, 0.02, 8, 12);
        const open = ambientOcclusion(map, p, n);
        const sky = 0.6 + 0.4 * n[1];
        color = ALBEDO.map((a, i) => a * ([1, 0.9, 0.75][i] * 1.2 * sun + [0.3, 0.38, 0.55][i] * sky * open)) as Rgb;
        color = mixRgb(background, color, Math.exp(-0.002 * m.t * m.t));
    }
    return color.map((c) => Math.max(c, 0) ** (1 / 2.2)) as Rgb;
}
