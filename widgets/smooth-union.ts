// widgets/smooth-union.ts — Level 2, "The smooth minimum": the same two circles joined by min (a
// crease) and by opSmoothUnion (a blend), with the blend radius k on a slider.
import { FullscreenWidget } from './base/fullscreen-widget.ts';
import { SMOOTH_SCHEMA, smoothStillColor } from '../lib/scenes/smooth-union.ts';
import { operatorLabels } from '../lib/ops.ts';
import { formatFixed } from '../lib/format.ts';
import type { Vec2 } from '../lib/vec.ts';
import scene from '../shaders/scenes/smooth-union.frag';
import { addReadout } from './parts/knobs.ts';
import { showText } from './parts/figure.ts';

export default class SmoothUnion extends FullscreenWidget<typeof SMOOTH_SCHEMA> {
    private readonly readout: HTMLOutputElement;

    constructor(figure: HTMLElement) {
        super(figure, scene, SMOOTH_SCHEMA);
        this.bindSlider('k');
        this.readout = addReadout(this.parts.knobs, 'what the blend does');
    }

    protected override showReadouts(): void {
        const { k } = this.state;
        const label = operatorLabels.opSmoothUnion;
        showText(this.readout, `left: min(a, b) · right: opSmoothUnion(a, b, ${formatFixed(2)(k)}), ${label.kind}, L = ${label.lipschitz} · ` +
            `it blends where |a − b| < k and lowers the field by up to k/4 = ${formatFixed(3)(k / 4)}`);
    }

    protected uniforms() {
        return { u_k: this.state.k };
    }

    protected override stillColor(fragCoord: Vec2, resolution: Vec2) {
        return smoothStillColor(fragCoord, resolution, this.state.k);
    }
}
