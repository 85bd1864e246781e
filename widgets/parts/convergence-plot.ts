// Level 3's convergence box: for the stepper's current ray, the field value at each step (the
// distance still to cover, at most) against the step number on a log scale, as an SVG built with
// DOM calls. Each series is one marcher's visits; the dashed line is the hit threshold ε·t.
import { FLOAT32_RESOLUTION, type MarchOptions, type MarchResult } from '../../lib/march.ts';
import type { Visit } from './stepper-overlay.ts';
import { element } from './figure.ts';

export type PlotSeries = { name: string; className: string; visits: readonly Visit[]; result: MarchResult };

const SVG = 'http://www.w3.org/2000/svg';
const WIDTH = 560;
const HEIGHT = 240;
const MARGIN = { left: 52, right: 14, top: 12, bottom: 34 };
const FLOOR = 1e-7; // distances below this are drawn on the floor (a hit may land at d ≤ 0)

export class ConvergencePlot {
    private readonly svg = document.createElementNS(SVG, 'svg');
    private readonly caption = element('p', 'convergence-counts');

    constructor(host: HTMLElement) {
        this.svg.setAttribute('viewBox', `0 0 ${WIDTH} ${HEIGHT}`);
        this.svg.setAttribute('class', 'convergence-plot');
        this.svg.setAttribute('role', 'img');
        this.caption.setAttribute('aria-live', 'polite');
        host.append(this.svg, this.caption);
    }

    show(series: readonly PlotSeries[], options: MarchOptions): void {
        const steps = Math.max(2, ...series.map((s) => s.visits.length));
        const values = series.flatMap((s) => s.visits.map((v) => Math.max(FLOOR, Math.abs(v.d))));
        const top = Math.ceil(Math.log10(Math.max(1, ...values)));
        const bottom = Math.floor(Math.log10(Math.min(options.epsilon * 0.1, ...values)));
        const x = (i: number) => MARGIN.left + (i / (steps - 1)) * (WIDTH - MARGIN.left - MARGIN.right);
        const y = (d: number) => MARGIN.top + ((top - Math.max(bottom, Math.log10(Math.max(FLOOR, d)))) / (top - bottom)) * (HEIGHT - MARGIN.top - MARGIN.bottom);
        const nodes: SVGElement[] = [];
        for (let decade = bottom; decade <= top; decade++) {
            nodes.push(svg('line', { x1: MARGIN.left, x2: WIDTH - MARGIN.right, y1: y(10 ** decade), y2: y(10 ** decade), class: 'plot-grid' }));
            nodes.push(svg('text', { x: MARGIN.left - 6, y: y(10 ** decade) + 4, class: 'plot-label plot-label-y' }, `1e${decade}`));
        }
        const tickEvery = Math.max(1, Math.ceil(steps / 10));
        for (let i = 0; i < steps; i += tickEvery) {
            nodes.push(svg('text', { x: x(i), y: HEIGHT - MARGIN.bottom + 16, class: 'plot-label plot-label-x' }, String(i + 1)));
        }
        nodes.push(svg('text', { x: (MARGIN.left + WIDTH) / 2, y: HEIGHT - 4, class: 'plot-label plot-label-x' }, 'step'));
        nodes.push(svg('text', { x: WIDTH - MARGIN.right - 4, y: MARGIN.top + 12, class: 'plot-label plot-label-y' }, 'f at each step (log scale); dashed: the hit threshold ε·t'));
        for (const s of series) {
            if (s.visits.length === 0) continue;
            // The threshold is 0 at t = 0, off any log scale: it is drawn from the second step on.
            const threshold = s.visits.flatMap((v, i) => (v.t > 0 ? [`${x(i)},${y(Math.max(options.epsilon, FLOAT32_RESOLUTION) * v.t)}`] : [])).join(' ');
            if (s === series[0] && threshold) nodes.push(svg('polyline', { points: threshold, class: 'plot-threshold' }));
            nodes.push(svg('polyline', { points: s.visits.map((v, i) => `${x(i)},${y(Math.abs(v.d))}`).join(' '), class: `plot-series ${s.className}` }));
            for (const [i, v] of s.visits.entries()) nodes.push(svg('circle', { cx: x(i), cy: y(Math.abs(v.d)), r: 2.5, class: `plot-point ${s.className}` }));
        }
        this.svg.replaceChildren(...nodes);
        this.svg.setAttribute('aria-label', `Field value against step number, log scale: ${series.map((s) => `${s.name}, ${s.visits.length} steps`).join('; ')}`);
        this.caption.textContent = series.map((s) => `${s.name}: ${s.result.steps} steps, ${s.result.status === 'hit' ? `hit at t = ${s.result.t.toFixed(4)}` : s.result.status}`).join(' · ');
    }
}

function svg(tag: string, attributes: Record<string, string | number>, text?: string): SVGElement {
    const node = document.createElementNS(SVG, tag);
    for (const [name, value] of Object.entries(attributes)) node.setAttribute(name, String(value));
    if (text !== undefined) node.textContent = text;
    return node;
}
