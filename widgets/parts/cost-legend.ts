// The key under first light: what white, black and orange-red mean, and in the step-cost view the
// viridis bar labelled in steps or evaluations, painted with the colour map's float64 twin.
import { viridis } from '../../lib/color.ts';
import { element } from './figure.ts';

/** The end of a renderer's scale: its colour tops out at MAX_STEPS evaluations, which every stage's together may pass. */
export const EVALUATIONS_TOP = (end: number) => `${end} or more`;

export class CostLegend {
    readonly root = element('div', 'cost-legend');
    private readonly bar = element('canvas', 'cost-legend-bar');
    private readonly ticks = element('div', 'cost-legend-ticks');
    private readonly costKey = element('div', 'cost-legend-scale');
    private readonly plainKey = element('p', 'cost-legend-key');
    private shown = ''; // the view and MAX_STEPS the key shows: new tick nodes every frame cost some 65 µs

    /**
     * `counted`: what the colour counts (a march's steps, or a whole renderer's evaluations of map());
     * `top`: the label of the scale's end, where the colour stops growing.
     */
    constructor(container: HTMLElement, counted = 'steps per pixel', private readonly top = (end: number) => `${end} = MAX_STEPS`) {
        this.bar.width = 256;
        this.bar.height = 1;
        this.bar.setAttribute('aria-hidden', 'true');
        const context = this.bar.getContext('2d');
        if (context) {
            const image = context.createImageData(256, 1);
            for (let i = 0; i < 256; i++) {
                const [r, g, b] = viridis(i / 255);
                image.data.set([r * 255, g * 255, b * 255, 255], i * 4);
            }
            context.putImageData(image, 0, 0);
        }
        this.costKey.append(element('span', 'cost-legend-title', counted), this.bar, this.ticks);
        this.plainKey.append(
            swatch('swatch-hit'), 'hit ', swatch('swatch-miss'), 'miss (passed the far limit) ', swatch('swatch-out'), 'out of steps',
        );
        this.root.append(this.costKey, this.plainKey);
        container.append(this.root);
    }

    show(stepCost: boolean, maxSteps: number): void {
        const shown = `${stepCost} ${maxSteps}`;
        if (shown === this.shown) return;
        this.shown = shown;
        this.costKey.hidden = !stepCost;
        this.plainKey.hidden = stepCost;
        // Quarters, or under four steps every count: evenly spaced ticks, none repeated.
        const marks = maxSteps < 4 ? Array.from({ length: maxSteps + 1 }, (_, i) => i)
            : [0, Math.round(maxSteps / 4), Math.round(maxSteps / 2), Math.round((3 * maxSteps) / 4), maxSteps];
        this.ticks.replaceChildren(...marks.map((m, i) => element('span', '', i === marks.length - 1 ? this.top(m) : String(m))));
    }
}

function swatch(className: string): HTMLElement {
    const node = element('span', `swatch ${className}`);
    node.setAttribute('aria-hidden', 'true');
    return node;
}
