// Picks the renderer's probed pixel: click, drag (mouse, touch, pen) or arrow keys on the picture,
// with a ring over the picture marking the pixel (SVG, placed by attributes: the page's CSP allows no inline style).
import type { Vec2 } from '../../lib/vec.ts';
import { roundScreen } from './renderer-state.ts';
import { SHIFT_FACTOR, arrowDirection, clientSize, startDrag } from './input.ts';

const SVG = 'http://www.w3.org/2000/svg';

const KEY_STEP = 0.02; // screen units per arrow key press

export class ProbePicker {
    private readonly layer = document.createElementNS(SVG, 'svg');
    private readonly ring = document.createElementNS(SVG, 'circle');
    private dragging = false;

    constructor(private readonly stage: HTMLElement, private readonly current: () => Vec2, private readonly onPick: (x: number, y: number) => void) {
        this.layer.setAttribute('class', 'probe-layer');
        this.layer.setAttribute('aria-hidden', 'true');
        this.ring.setAttribute('class', 'probe-ring');
        this.ring.setAttribute('r', '9');
        this.layer.append(this.ring);
        stage.append(this.layer);
        stage.tabIndex = 0;
        stage.classList.add('probe-stage');
        stage.setAttribute('role', 'application');
        stage.setAttribute('aria-label', 'The renderer’s picture: click or drag to probe a pixel; arrow keys move the probe, Shift for larger steps');
        stage.addEventListener('pointerdown', (event) => {
            this.dragging = true;
            startDrag(stage, event);
            this.pickAt(event);
        });
        stage.addEventListener('pointermove', (event) => this.dragging && this.pickAt(event));
        const release = () => (this.dragging = false);
        stage.addEventListener('pointerup', release);
        stage.addEventListener('pointercancel', release);
        stage.addEventListener('keydown', (event) => this.keyDown(event));
    }

    /** Puts the ring over the probed point, given in screen coordinates. */
    show(uv: Vec2): void {
        const box = this.size();
        const shorter = Math.min(box[0], box[1]);
        this.ring.setAttribute('cx', `${(100 * (box[0] / 2 + (uv[0] * shorter) / 2)) / box[0]}%`);
        this.ring.setAttribute('cy', `${(100 * (box[1] / 2 - (uv[1] * shorter) / 2)) / box[1]}%`);
    }

    private size(): Vec2 {
        const [width, height] = clientSize(this.stage);
        return [width || 2, height || 1];
    }

    private pickAt(event: PointerEvent): void {
        const box = this.stage.getBoundingClientRect();
        const shorter = Math.min(box.width, box.height);
        const x = (2 * (event.clientX - box.left) - box.width) / shorter;
        const y = (box.height - 2 * (event.clientY - box.top)) / shorter;
        this.onPick(roundScreen(x), roundScreen(y));
    }

    private keyDown(event: KeyboardEvent): void {
        const move = arrowDirection(event);
        if (!move) return;
        event.preventDefault();
        const [x, y] = this.current();
        const step = event.shiftKey ? SHIFT_FACTOR * KEY_STEP : KEY_STEP;
        this.onPick(roundScreen(x + move[0] * step), roundScreen(y + move[1] * step));
    }
}
