// Level 3's convergence box: for the stepper's current ray, the field value at each evaluation
// (the distance still to cover, at most) against the evaluation number on a log scale, as an SVG
// built with DOM calls: the library's march (ω = 1) beside the same ray over-relaxed with the
// overlap fall-back (Keinert et al. 2014, ω on a slider) and automatically relaxed (Bán & Valasek
// 2023). The dashed line is the hit threshold ε·t. Inside a closed box it waits: the plot is built
// when the box opens (or the page is printed), not on every move of the stepper's ray.
import { FLOAT32_RESOLUTION, type MarchOptions, type MarchResult } from '../../lib/march.ts';
import { raymarchAutoRelaxed, raymarchOverRelaxed } from '../../lib/march-relaxed.ts';
import type { Vec2 } from '../../lib/vec.ts';
import type { Visit } from './stepper-overlay.ts';
import { element } from './figure.ts';
import { type Slider, addSlider } from './knobs.ts';
import { formatFixed } from '../../lib/format.ts';

/** The stepper's ray and its own march, which the plot shows first. */
export type PlotRay = { map: (q: Vec2) => number; ro: Vec2; rd: Vec2; options: MarchOptions; visits: readonly Visit[]; result: MarchResult };

export const OMEGA_RANGE = { min: 1, max: 1.95, default: 1.6 };

export type PlotSeries = { name: string; className: string; visits: readonly Visit[]; result: MarchResult };

const SVG = 'http://www.w3.org/2000/svg';
const WIDTH = 560;
const HEIGHT = 240;
const MARGIN = { left: 52, right: 14, top: 12, bottom: 34 };
const FLOOR = 1e-7; // distances below this are drawn on the floor (a hit may land at d ≤ 0)

export class ConvergencePlot {
    private readonly svg = document.createElementNS(SVG, 'svg');
    private readonly caption = element('p', 'convergence-counts');
    private readonly omegaSlider: Slider;
    private omega = OMEGA_RANGE.default;
    private ray: PlotRay | null = null;
    private stale = false;
    private readonly box: HTMLDetailsElement | null;

    constructor(host: HTMLElement) {
        this.svg.setAttribute('viewBox', `0 0 ${WIDTH} ${HEIGHT}`);
        this.svg.setAttribute('class', 'convergence-plot');
        this.svg.setAttribute('role', 'img');
        this.caption.setAttribute('aria-live', 'polite');
        const knobs = element('div', 'knobs convergence-knobs');
        this.omegaSlider = addSlider(knobs, {
            label: 'ω', description: 'over-relaxation factor of the comparison march',
            ...OMEGA_RANGE, step: 0.05, value: this.omega, format: formatFixed(2),
            onInput: (omega) => {
                this.omega = omega;
                if (this.ray) this.showRay(this.ray);
            },
        });
        host.append(this.svg, knobs, this.caption);
        this.box = host.closest('details');
        this.box?.addEventListener('toggle', () => this.box!.open && this.catchUp());
        window.addEventListener('beforeprint', () => this.catchUp());
    }

    /** Marches the stepper's ray the two relaxed ways and plots all three (once its box is open). */
    showRay(ray: PlotRay): void {
        this.ray = ray;
        this.stale = this.box !== null && !this.box.open;
        if (!this.stale) this.plot(ray);
    }

    private catchUp(): void {
        if (!this.stale || !this.ray) return;
        this.stale = false;
        this.plot(this.ray);
    }

    private plot(ray: PlotRay): void {
        this.omegaSlider.set(this.omega);
        const relaxedVisits: Visit[] = [];
        const relaxed = raymarchOverRelaxed(ray.map, ray.ro, ray.rd, { ...ray.options, omega: this.omega }, (t, d) => relaxedVisits.push({ t, d }));
        const autoVisits: Visit[] = [];
        const auto = raymarchAutoRelaxed(ray.map, ray.ro, ray.rd, ray.options, (t, d) => autoVisits.push({ t, d }));
        this.show([
            { name: 'ω = 1 (the library)', className: 'series-plain', visits: ray.visits, result: ray.result },
            { name: `ω = ${this.omega.toFixed(2)} with fall-back`, className: 'series-relaxed', visits: relaxedVisits, result: relaxed },
            { name: 'automatic relaxation', className: 'series-auto', visits: autoVisits, result: auto },
        ], ray.options);
    }

    private show(series: readonly PlotSeries[], options: MarchOptions): void {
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
        nodes.push(svg('text', { x: (MARGIN.left + WIDTH) / 2, y: HEIGHT - 4, class: 'plot-label plot-label-x' }, 'evaluation of the field'));
        nodes.push(svg('text', { x: WIDTH - MARGIN.right - 4, y: MARGIN.top + 12, class: 'plot-label plot-label-y' }, 'f at each evaluation (log scale); dashed: the hit threshold ε·t'));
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
        this.caption.replaceChildren(...series.map((s) => {
            const line = element('span', `convergence-count ${s.className}`);
            line.textContent = `${s.name}: ${s.result.steps} evaluations, ${s.result.status === 'hit' ? `hit at t = ${s.result.t.toFixed(4)}` : s.result.status}`;
            return line;
        }));
    }
}

function svg(tag: string, attributes: Record<string, string | number>, text?: string): SVGElement {
    const node = document.createElementNS(SVG, tag);
    for (const [name, value] of Object.entries(attributes)) node.setAttribute(name, String(value));
    if (text !== undefined) node.textContent = text;
    return node;
}
