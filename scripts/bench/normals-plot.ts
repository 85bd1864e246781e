// The normals benchmark's figure, drawn as SVG text: p99 angular error against h on log axes, one
// colour per estimator, solid for the GPU in float32 and dashed for the float64 twin. Where a solid
// line leaves its dashed one, float32 rounding noise has taken over from the estimator's own error.
import type { NormalsRow } from './normals.ts';

const COLOURS: Record<string, string> = { forward: '#d62728', central: '#1f77b4', tetrahedral: '#2ca02c' };
const BOX = { width: 640, height: 340, left: 70, right: 200, top: 36, bottom: 50 };

export function normalsPlot(rows: NormalsRow[]): string {
    const w = BOX.width - BOX.left - BOX.right, h = BOX.height - BOX.top - BOX.bottom;
    const errors = rows.flatMap((r) => [r.gpuP99, r.twinP99]).map((e) => Math.max(e, 1e-6));
    const [y0, y1] = [Math.floor(Math.log10(Math.min(...errors))), Math.ceil(Math.log10(Math.max(...errors)))];
    const [x0, x1] = [-6, -1];
    const sx = (v: number) => BOX.left + ((Math.log10(v) - x0) / (x1 - x0)) * w;
    const sy = (v: number) => BOX.top + h - ((Math.log10(Math.max(v, 1e-6)) - y0) / (y1 - y0)) * h;
    const parts = [
        `<text x="${BOX.left}" y="20" font-weight="bold">Normal error against h: p99 over the reference scenes' hit points</text>`,
        `<rect x="${BOX.left}" y="${BOX.top}" width="${w}" height="${h}" fill="none" stroke="#888"/>`,
    ];
    for (let e = y0; e <= y1; e++) {
        parts.push(`<line x1="${BOX.left}" x2="${BOX.left + w}" y1="${sy(10 ** e)}" y2="${sy(10 ** e)}" stroke="#ddd"/>`);
        parts.push(`<text x="${BOX.left - 6}" y="${sy(10 ** e) + 4}" text-anchor="end">1e${e}°</text>`);
    }
    for (let e = x0; e <= x1; e++) parts.push(`<text x="${sx(10 ** e)}" y="${BOX.top + h + 16}" text-anchor="middle">1e${e}</text>`);
    parts.push(`<text x="${BOX.left + w / 2}" y="${BOX.height - 12}" text-anchor="middle">h (scene units; the shapes are about 1 across)</text>`);
    const names = [...new Set(rows.map((r) => r.estimator))];
    names.forEach((name, i) => {
        const series = rows.filter((r) => r.estimator === name).sort((a, b) => a.h - b.h);
        for (const [key, dash, label] of [['gpuP99', '', 'GPU float32'], ['twinP99', ' stroke-dasharray="5 4"', 'twin float64']] as const) {
            const points = series.map((r) => `${sx(r.h).toFixed(1)},${sy(r[key]).toFixed(1)}`).join(' ');
            parts.push(`<polyline points="${points}" fill="none" stroke="${COLOURS[name]}" stroke-width="2"${dash}/>`);
            const y = BOX.top + 14 + (i * 2 + (dash ? 1 : 0)) * 18;
            parts.push(`<line x1="${BOX.left + w + 12}" x2="${BOX.left + w + 36}" y1="${y - 4}" y2="${y - 4}" stroke="${COLOURS[name]}" stroke-width="2"${dash}/>`);
            parts.push(`<text x="${BOX.left + w + 40}" y="${y}">${name}, ${label}</text>`);
        }
    });
    return `<svg xmlns="http://www.w3.org/2000/svg" width="${BOX.width}" height="${BOX.height}" font-family="sans-serif" font-size="11">\n${parts.join('\n')}\n</svg>\n`;
}
