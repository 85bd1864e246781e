// The report's figure, drawn as SVG text: depth error (p99, pixel footprints) against cost, one
// series per marcher through the five epsilons at MAX_STEPS = 512, averaged over the reference
// scenes; the left panel's cost is mean evaluations per ray, the right panel's GPU ms per frame.
import type { Row } from './march-rows.ts';

const COLOURS = ['#1f77b4', '#d62728', '#9467bd', '#2ca02c', '#ff7f0e'];
const PANEL = { width: 420, height: 300, left: 64, right: 16, top: 36, bottom: 48 };

type Point = { x: number; y: number; label: string };
type Series = { name: string; points: Point[] };

function logTicks(min: number, max: number): number[] {
    const ticks: number[] = [];
    for (let e = Math.floor(Math.log10(min)); e <= Math.ceil(Math.log10(max)); e++) ticks.push(10 ** e);
    return ticks;
}

function panel(series: Series[], title: string, xLabel: string, offsetX: number): string {
    const xs = series.flatMap((s) => s.points.map((p) => p.x));
    const ys = series.flatMap((s) => s.points.map((p) => Math.max(p.y, 1e-3)));
    const [x0, x1] = [Math.min(...xs) * 0.9, Math.max(...xs) * 1.1];
    const yTicks = logTicks(Math.min(...ys), Math.max(...ys));
    const [y0, y1] = [yTicks[0], yTicks.at(-1)!];
    const w = PANEL.width - PANEL.left - PANEL.right;
    const h = PANEL.height - PANEL.top - PANEL.bottom;
    const sx = (x: number) => offsetX + PANEL.left + ((x - x0) / (x1 - x0)) * w;
    const sy = (y: number) => PANEL.top + h - ((Math.log10(Math.max(y, 1e-3)) - Math.log10(y0)) / (Math.log10(y1) - Math.log10(y0))) * h;
    const parts: string[] = [];
    parts.push(`<text x="${offsetX + PANEL.left}" y="20" font-weight="bold">${title}</text>`);
    parts.push(`<rect x="${offsetX + PANEL.left}" y="${PANEL.top}" width="${w}" height="${h}" fill="none" stroke="#888"/>`);
    for (const tick of yTicks) {
        parts.push(`<line x1="${offsetX + PANEL.left}" x2="${offsetX + PANEL.left + w}" y1="${sy(tick)}" y2="${sy(tick)}" stroke="#ddd"/>`);
        parts.push(`<text x="${offsetX + PANEL.left - 6}" y="${sy(tick) + 4}" text-anchor="end">${tick >= 1 ? tick : tick.toExponential(0)}</text>`);
    }
    for (let i = 0; i <= 4; i++) {
        const x = x0 + ((x1 - x0) * i) / 4;
        parts.push(`<text x="${sx(x)}" y="${PANEL.top + h + 16}" text-anchor="middle">${x.toFixed(1)}</text>`);
    }
    parts.push(`<text x="${offsetX + PANEL.left + w / 2}" y="${PANEL.height - 10}" text-anchor="middle">${xLabel}</text>`);
    parts.push(`<text transform="translate(${offsetX + 14} ${PANEL.top + h / 2}) rotate(-90)" text-anchor="middle">p99 depth error (pixel footprints)</text>`);
    series.forEach((s, i) => {
        const path = s.points.map((p, k) => `${k ? 'L' : 'M'}${sx(p.x).toFixed(1)},${sy(p.y).toFixed(1)}`).join(' ');
        parts.push(`<path d="${path}" fill="none" stroke="${COLOURS[i % COLOURS.length]}" stroke-width="2"/>`);
        for (const p of s.points) parts.push(`<circle cx="${sx(p.x).toFixed(1)}" cy="${sy(p.y).toFixed(1)}" r="3" fill="${COLOURS[i % COLOURS.length]}"><title>${s.name}, ε = ${p.label}</title></circle>`);
    });
    return parts.join('\n');
}

export function errorVersusTimePlot(rows: Row[], maxSteps: number): string {
    const marchers = [...new Set(rows.map((r) => r.marcher))];
    const epsilonLabels = [...new Set(rows.map((r) => r.epsilonLabel.replace(/ \(.*\)$/, '')))];
    const seriesFor = (cost: (r: Row) => number): Series[] => marchers.map((name) => ({
        name,
        points: epsilonLabels.map((label) => {
            const group = rows.filter((r) => r.marcher === name && r.maxSteps === maxSteps && r.epsilonLabel.startsWith(label));
            const mean = (f: (r: Row) => number) => group.reduce((sum, r) => sum + f(r), 0) / group.length;
            return { x: mean(cost), y: mean((r) => r.depthP99), label };
        }),
    }));
    const legend = marchers.map((name, i) => `<g transform="translate(${PANEL.left + i * 210} ${PANEL.height + 8})"><rect width="14" height="4" y="-4" fill="${COLOURS[i % COLOURS.length]}"/><text x="20">${name}</text></g>`).join('\n');
    return [
        `<svg xmlns="http://www.w3.org/2000/svg" width="${2 * PANEL.width}" height="${PANEL.height + 24}" font-family="sans-serif" font-size="12">`,
        `<rect width="100%" height="100%" fill="#fff"/>`,
        panel(seriesFor((r) => r.meanEvaluations), `Error against evaluations (MAX_STEPS = ${maxSteps})`, 'mean SDF evaluations per ray', 0),
        panel(seriesFor((r) => r.gpuMs), 'Error against GPU time', 'GPU ms per frame (median of 30)', PANEL.width),
        legend,
        '</svg>',
    ].join('\n') + '\n';
}
