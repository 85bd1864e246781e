// The budget's report on the picture: the view drawn small with LOOP_REPORT, whose first channel in
// each pixel is the line of the first loop of the reader's code that the budget cut there (0 where
// none was), so the figure can name the loops that would have run on.
import type { PixelReadback } from '../base/offscreen.ts';

/** The report's size: the picture's 4 : 3 view, 3 072 pixels. */
const REPORT_SIZE = [64, 48] as const;

type Renders = { renderPixels(width: number, height: number, options: { float: boolean; defines: Record<string, boolean> }): PixelReadback };

/** The lines of the loops the budget cut short somewhere in the view, in order. */
export function cutLoopLines(widget: Renders): number[] {
    const { data } = widget.renderPixels(...REPORT_SIZE, { float: true, defines: { LOOP_REPORT: true } });
    const lines = new Set<number>();
    for (let i = 0; i < data.length; i += 4) if (data[i] > 0) lines.add(data[i]);
    return [...lines].sort((a, b) => a - b);
}
