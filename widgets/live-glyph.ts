// widgets/live-glyph.ts — Level 5, "Where the idea lives": a letter drawn at load time with the
// system font, reduced to a bitmap and a distance texture of the same size, both magnified.
import { FullscreenWidget, type Uniforms } from './base/fullscreen-widget.ts';
import type { Target } from './base/gl-widget.ts';
import type { Defines } from '../lib/glsl/compose.ts';
import type { Program } from '../lib/gl/program.ts';
import type { Rgb } from '../lib/color.ts';
import type { Vec2 } from '../lib/vec.ts';
import { formatFixed } from '../lib/format.ts';
import type { Mask } from '../lib/glyph/distance-transform.ts';
import { type GlyphSource, type GlyphTexture, buildGlyphTexture, glyphSource } from '../lib/glyph/glyph-texture.ts';
import { LIVE_GLYPH, LIVE_GLYPH_SCHEMA, type GlyphView, describeEffect, liveGlyphColor, texelPixels } from '../lib/scenes/live-glyph.ts';
import { uploadGlyphTexture } from '../lib/gl/upload-glyph.ts';
import scene from '../shaders/scenes/live-glyph.frag';
import { element, showText } from './parts/figure.ts';
import { addButton, addReadout } from './parts/knobs.ts';
import { ZoomPan } from './parts/zoom-pan.ts';
import { clientSize } from './parts/input.ts';
import { rasterizeLetter } from './parts/font-glyph.ts';

const fixed1 = formatFixed(1);

export default class LiveGlyph extends FullscreenWidget<typeof LIVE_GLYPH_SCHEMA> {
    private readonly readout: HTMLOutputElement;
    private readonly labels: HTMLElement[];
    private glyph: GlyphSource;
    private glyphLetter: string;
    private texture: GlyphTexture;
    /** The source the texture was built from: a new letter or mask needs a new texture. */
    private textureGlyph: GlyphSource;
    private glTexture: WebGLTexture | null = null;
    private uploaded: GlyphTexture | null = null;

    constructor(figure: HTMLElement) {
        super(figure, scene, LIVE_GLYPH_SCHEMA);
        this.glyphLetter = this.state.letter;
        this.glyph = glyphSource(rasterizeLetter(this.state.letter, LIVE_GLYPH.maskResolution));
        this.texture = buildGlyphTexture(this.glyph, Number(this.state.size));
        this.textureGlyph = this.glyph;
        this.labels = ['glyph-label', 'glyph-label glyph-label-right'].map((name) => element('span', name));
        this.parts.stage.append(...this.labels);
        this.bindSlider('zoom');
        this.bindChoice('effect');
        this.bindChoice('size');
        this.bindChoice('letter');
        // Zoomed far in over an empty corner, the letter can be anywhere: one press shows it whole again.
        addButton(this.parts.knobs, 'Re-centre', () => this.set({ zoom: LIVE_GLYPH_SCHEMA.zoom.default, cx: LIVE_GLYPH_SCHEMA.cx.default, cy: LIVE_GLYPH_SCHEMA.cy.default }));
        this.readout = addReadout(this.parts.knobs, 'what the magnified textures show');
        new ZoomPan(this.parts.canvas, {
            get: () => this.view,
            set: (view) => this.set({ zoom: view.zoom, cx: view.center[0], cy: view.center[1] }),
            zoomRange: LIVE_GLYPH.zoomRange,
        });
    }

    /** Replaces the letter with a bitmap of one's own (tests and goldens pass a deterministic one); the letter knob draws a font letter again. */
    useMask(mask: Mask): void {
        this.glyph = glyphSource(mask);
        this.set({});
    }

    /** The texture both panels show now (two bytes a texel: distance, bitmap). */
    get glyphTexture(): GlyphTexture {
        return this.texture;
    }

    private get view(): GlyphView {
        return { center: [this.state.cx, this.state.cy], zoom: this.state.zoom };
    }

    protected override stateChanged(): void {
        const { size, letter } = this.state;
        if (letter !== this.glyphLetter) {
            this.glyphLetter = letter;
            this.glyph = glyphSource(rasterizeLetter(letter, LIVE_GLYPH.maskResolution));
        }
        if (this.glyph !== this.textureGlyph || Number(size) !== this.texture.size) {
            this.texture = buildGlyphTexture(this.glyph, Number(size));
            this.textureGlyph = this.glyph;
        }
    }

    /** The panels' labels and the readout: after the frame's draw call, while the GPU draws. */
    protected override showReadouts(): void {
        const { zoom, effect, size } = this.state;
        showText(this.labels[0], `bitmap ${size} × ${size}`);
        showText(this.labels[1], `distance ${size} × ${size}`);
        const texel = texelPixels(clientSize(this.parts.canvas)[1] || this.parts.canvas.height, zoom, Number(size));
        showText(this.readout, `one texel spans ${fixed1(texel)} screen pixels · each texture ${Number(size) ** 2} bytes · ${describeEffect(effect)}`);
    }

    protected override defines(): Defines {
        const feature = LIVE_GLYPH.effectDefines[this.state.effect];
        return feature ? { [feature]: true } : {};
    }

    protected uniforms(_target: Target): Uniforms {
        return { u_center: this.view.center, u_zoom: this.state.zoom };
    }

    protected override setup(gl: WebGL2RenderingContext): void {
        this.glTexture = gl.createTexture();
        this.uploaded = null;
    }

    /** The pass reads the glyph texture on unit 0: it is bound, and sent again only when it changed. */
    protected override draw(gl: WebGL2RenderingContext, program: Program, target: Target): void {
        gl.activeTexture(gl.TEXTURE0);
        gl.bindTexture(gl.TEXTURE_2D, this.glTexture);
        if (this.uploaded !== this.texture) {
            uploadGlyphTexture(gl, this.texture);
            this.uploaded = this.texture;
        }
        super.draw(gl, program, target);
    }

    protected override stillColor(fragCoord: Vec2, resolution: Vec2): Rgb {
        return liveGlyphColor(fragCoord, resolution, this.view, this.texture, this.state.effect);
    }
}
