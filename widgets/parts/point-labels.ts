// Names beside the points a reader drags on a flat figure (the probes p and q), as text over the
// picture: the same on the live canvas and on the still drawn without WebGL2.
import { planeToPointer } from '../../lib/plane.ts';
import type { Vec2 } from '../../lib/vec.ts';
import { element } from './figure.ts';
import { clientSize } from './input.ts';

export class PointLabels {
    private readonly labels: HTMLElement[];
    private readonly placed: string[] = []; // each label's last position: an unchanged one is not written again

    constructor(private readonly stage: HTMLElement, names: readonly string[], private readonly halfHeight: number) {
        this.labels = names.map((name) => {
            const label = element('span', 'point-label', name);
            label.setAttribute('aria-hidden', 'true'); // the readouts and the handles' names already say it
            stage.append(label);
            return label;
        });
    }

    /** Puts each name just above and right of its point, in percent of the stage so a resize keeps it there. */
    place(points: readonly Vec2[]): void {
        const size = clientSize(this.stage);
        if (size[0] === 0 || size[1] === 0) return;
        points.forEach((point, i) => {
            const [x, y] = planeToPointer(point, size, this.halfHeight);
            const [left, top] = [`${(100 * x) / size[0]}%`, `${(100 * y) / size[1]}%`];
            if (this.placed[i] === `${left} ${top}`) return;
            this.placed[i] = `${left} ${top}`;
            Object.assign(this.labels[i].style, { left, top });
        });
    }
}
