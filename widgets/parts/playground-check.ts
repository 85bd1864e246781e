// The field check on the GPU: a small float render of shaders/playground/fieldCheck.glsl over the
// picture's view, whose largest |∇f| is judged against the code's declared MAP_LIPSCHITZ.
import { type FieldVerdict, declaredLipschitz, fieldVerdict } from '../../lib/playground/field-check.ts';
import type { PixelReadback } from '../base/offscreen.ts';

/** The check's size: 1 600 rays of twelve points each, spread over the view. */
const CHECK_SIZE = [64, 25] as const;

type Renders = { renderPixels(width: number, height: number, options: { float: boolean; defines: Record<string, boolean> }): PixelReadback };

export type FieldCheck = { most: number; samples: number; verdict: FieldVerdict };

export function runFieldCheck(widget: Renders, source: string): FieldCheck {
    const { data } = widget.renderPixels(...CHECK_SIZE, { float: true, defines: { FIELD_CHECK: true } });
    let most = 0;
    let samples = 0;
    for (let i = 0; i < data.length; i += 4) {
        if (!Number.isFinite(data[i])) continue;
        most = Math.max(most, data[i]);
        samples++;
    }
    return { most, samples, verdict: fieldVerdict(most, samples, declaredLipschitz(source)) };
}
