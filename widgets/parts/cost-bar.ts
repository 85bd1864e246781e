// Beside the renderer's picture: what a pixel costs, as map() evaluations per pixel split by the
// stage that asked (primary and reflection marches, normals, shadow march, occlusion taps),
// averaged over a frame the GPU counted. The bar is SVG, sized by attributes (no inline style under the CSP).
import { element } from './figure.ts';

const SVG = 'http://www.w3.org/2000/svg';

export const COST_PARTS = ['marches', 'normals', 'shadow march', 'occlusion taps'] as const;

export class CostBar {
    private readonly bar = document.createElementNS(SVG, 'svg');
    private readonly segments = COST_PARTS.map((_, i) => {
        const rect = document.createElementNS(SVG, 'rect');
        rect.setAttribute('class', `cost-part-${i}`);
        rect.setAttribute('height', '100%');
        return rect;
    });
    private readonly key = element('p', 'cost-bar-key');

    constructor(container: HTMLElement) {
        const root = element('div', 'cost-bar');
        root.append(element('span', 'cost-bar-title', 'map() evaluations per pixel, by stage'), this.bar, this.key);
        this.bar.setAttribute('class', 'cost-bar-track');
        this.bar.setAttribute('aria-hidden', 'true');
        this.bar.append(...this.segments);
        this.key.setAttribute('aria-live', 'polite');
        container.append(root);
    }

    /** Mean evaluations per pixel for each part; the bar's full width is `scale` evaluations. */
    show(means: readonly number[], scale: number): void {
        const total = means.reduce((sum, x) => sum + x, 0);
        let used = 0; // evaluations already drawn, left of this part
        means.forEach((mean, i) => {
            const shown = Math.min(mean, Math.max(scale - used, 0));
            this.segments[i].setAttribute('x', `${(100 * used) / scale}%`);
            this.segments[i].setAttribute('width', `${(100 * shown) / scale}%`);
            used += shown;
        });
        this.key.replaceChildren(
            element('strong', '', `${total.toFixed(1)} per pixel: `),
            // Each swatch and its label in one unbreakable part, so a narrow key wraps between parts only.
            ...means.map((mean, i) => {
                const part = element('span', 'cost-bar-part');
                part.append(element('span', `cost-swatch cost-part-${i}`), `${COST_PARTS[i]} ${mean.toFixed(1)}`);
                return part;
            }),
        );
    }

    unavailable(reason: string): void {
        this.segments.forEach((segment) => segment.setAttribute('width', '0'));
        this.key.textContent = `The evaluation counts could not be read back: ${reason}`;
    }
}
