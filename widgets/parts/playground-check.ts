// The field check on the GPU: a small float render of shaders/playground/fieldCheck.glsl over the
// picture's view, whose numbers along each ray (the largest |∇f|, where the field first stopped
// being a finite number, map() at the camera, a hit) make the verdict of lib/playground/field-check.ts.
import { type FieldVerdict, declaredLipschitz, fieldVerdict } from '../../lib/playground/field-check.ts';
import { playgroundRay } from '../../lib/playground/render.ts';
import { type Vec3, add, scale } from '../../lib/vec.ts';
import type { PixelReadback } from '../base/offscreen.ts';

/** The check's size: 1 600 rays of twelve points each, spread over the view. */
const CHECK_SIZE = [64, 25] as const;
/** What fieldCheck.glsl writes in its fourth channel: 0 is a pixel map() discarded. */
const HIT = 2;

type Renders = { eye: Vec3; renderPixels(width: number, height: number, options: { float: boolean; defines: Record<string, boolean> }): PixelReadback };

export function runFieldCheck(widget: Renders, source: string): FieldVerdict {
    const [width, height] = CHECK_SIZE;
    const { data } = widget.renderPixels(width, height, { float: true, defines: { FIELD_CHECK: true } });
    const found = { rays: width * height, written: 0, hits: 0, atEye: 0, most: 0, broken: [] as Vec3[] };
    for (let i = 0; i < found.rays; i++) {
        const [most, brokenAt, atEye, status] = data.subarray(4 * i, 4 * i + 4);
        if (status === 0) continue;
        found.written++;
        found.atEye = atEye;
        if (status === HIT) found.hits++;
        if (Number.isFinite(most)) found.most = Math.max(found.most, most);
        if (brokenAt >= 0) {
            const ray = playgroundRay([(i % width) + 0.5, Math.floor(i / width) + 0.5], [width, height], widget.eye, [0, 0, 0]);
            found.broken.push(add(widget.eye, scale(ray, brokenAt)));
        }
    }
    return fieldVerdict(found, declaredLipschitz(source));
}
