// A small bar chart under a picture (Level 5): one labelled bar per part of a cost, e.g. each
// bounce's evaluations per pixel, scaled to the largest, with its number beside it.
import { element } from './figure.ts';

export class CostBars {
    readonly root = element('div', 'cost-bars');
    private readonly rows: { row: HTMLElement; fill: HTMLElement; value: HTMLElement }[];

    constructor(container: HTMLElement, title: string, labels: string[]) {
        this.root.setAttribute('role', 'group');
        this.root.setAttribute('aria-label', title);
        this.root.append(element('span', 'cost-bars-title', title));
        this.rows = labels.map((label) => {
            const row = element('div', 'cost-bars-row');
            const track = element('span', 'cost-bars-track');
            const fill = element('span', 'cost-bars-fill');
            track.setAttribute('aria-hidden', 'true');
            track.append(fill);
            const value = element('span', 'cost-bars-value');
            row.append(element('span', 'cost-bars-label', label), track, value);
            this.root.append(row);
            return { row, fill, value };
        });
        container.append(this.root);
    }

    /** One value per bar; a bar whose value is null is hidden (a bounce the ray does not make). */
    show(values: (number | null)[], format: (x: number) => string): void {
        const largest = Math.max(1e-9, ...values.map((v) => v ?? 0));
        this.rows.forEach(({ row, fill, value }, i) => {
            const v = values[i];
            row.hidden = v === null;
            if (v === null) return;
            fill.style.width = `${(100 * v) / largest}%`;
            value.textContent = format(v);
        });
    }
}
