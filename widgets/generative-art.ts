// widgets/generative-art.ts — Level 2, "A field of your own": five knobs over one field built from
// the level's algebra; the figure's Save PNG keeps the picture.
import { FullscreenWidget } from './base/fullscreen-widget.ts';
import { ART_SCHEMA, artStillColor } from '../lib/scenes/generative-art.ts';
import type { Vec2 } from '../lib/vec.ts';
import scene from '../shaders/scenes/generative-art.frag';

export default class GenerativeArt extends FullscreenWidget<typeof ART_SCHEMA> {
    constructor(figure: HTMLElement) {
        super(figure, scene, ART_SCHEMA);
        for (const key of ['period', 'blend', 'warp', 'rings', 'hue'] as const) this.bindSlider(key);
    }

    protected uniforms() {
        const s = this.state;
        return { u_period: s.period, u_blend: s.blend, u_warp: s.warp, u_rings: s.rings, u_hue: s.hue };
    }

    protected override stillColor(fragCoord: Vec2, resolution: Vec2) {
        return artStillColor(fragCoord, resolution, this.state);
    }
}
