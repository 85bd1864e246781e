// widgets/live-glyph.ts — Level 5, "Where the idea lives": a letter drawn at load time with the
// system font, reduced to a bitmap and a distance texture of the same size, both magnified.
import { GLWidget, type ProgramSpec, type Target } from '../lib/widget.ts';
import { type Program, setUniforms } from '../lib/gl/program.ts';
import type { Schema } from '../lib/state.ts';
import type { Mask } from '../lib/glyph/distance-transform.ts';
import { type GlyphSource, type GlyphTexture, buildGlyphTexture, glyphSource } from '../lib/glyph/glyph-texture.ts';
import { GLYPH_EFFECTS, LIVE_GLYPH, type GlyphEffect, type GlyphView, describeEffect, liveGlyphColor, texelPixels } from '../lib/scenes/live-glyph.ts';
import scene from '../shaders/scenes/live-glyph.frag';
import { paintPixels } from './parts/fallback.ts';
import { element } from './parts/figure.ts';
import { type Slider, addReadout, addSlider, formatFixed } from './parts/knobs.ts';
import { type Choice, addChoice } from './parts/choice.ts';
import { ZoomPan } from './parts/zoom-pan.ts';
import { rasterizeLetter } from './parts/font-glyph.ts';
import { uploadGlyphTexture } from '../lib/gl/upload-glyph.ts';

const SCHEMA = {
    zoom: { kind: 'number', min: LIVE_GLYPH.zoomRange[0], max: LIVE_GLYPH.zoomRange[1], default: 1.25 },
    cx: { kind: 'number', min: 0, max: 1, default: 0.5 },
    cy: { kind: 'number', min: 0, max: 1, default: 0.5 },
    effect: { kind: 'choice', options: GLYPH_EFFECTS, default: 'plain' as GlyphEffect },
    size: { kind: 'choice', options: LIVE_GLYPH.sizes, default: '64' as (typeof LIVE_GLYPH.sizes)[number] },
    letter: { kind: 'choice', options: LIVE_GLYPH.letters, default: 'g' as (typeof LIVE_GLYPH.letters)[number] },
} satisfies Schema;

export default class LiveGlyph extends GLWidget<typeof SCHEMA> {
    private readonly slider: Slider;
    private readonly choices: { [K in 'effect' | 'size' | 'letter']: Choice<(typeof SCHEMA)[K]['options'][number]> };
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
        super(figure, SCHEMA);
        this.glyphLetter = this.state.letter;
        this.glyph = glyphSource(rasterizeLetter(this.state.letter, LIVE_GLYPH.maskResolution));
        this.texture = buildGlyphTexture(this.glyph, Number(this.state.size));
        this.textureGlyph = this.glyph;
        this.labels = ['glyph-label', 'glyph-label glyph-label-right'].map((name) => element('span', name));
        this.parts.stage.append(...this.labels);
        this.slider = addSlider(this.parts.knobs, {
            label: 'zoom', description: 'magnification of both textures', ...SCHEMA.zoom, step: 0.01, scale: 'log', value: this.state.zoom,
            format: (zoom) => `${formatFixed(1)(zoom)}×`, onInput: (zoom) => this.set({ zoom }),
        });
        this.choices = {
            effect: addChoice(this.parts.knobs, 'effect', GLYPH_EFFECTS.map((value) => ({ value, label: value })), this.state.effect, (effect) => this.set({ effect })),
            size: addChoice(this.parts.knobs, 'texture size', LIVE_GLYPH.sizes.map((value) => ({ value, label: `${value}²` })), this.state.size, (size) => this.set({ size })),
            letter: addChoice(this.parts.knobs, 'letter', LIVE_GLYPH.letters.map((value) => ({ value, label: value })), this.state.letter, (letter) => this.set({ letter })),
        };
        this.readout = addReadout(this.parts.knobs, 'what the magnified textures show');
        new ZoomPan(this.parts.canvas, {
            get: () => this.view,
            set: (view) => this.set({ zoom: view.zoom, cx: view.center[0], cy: view.center[1] }),
            zoomRange: LIVE_GLYPH.zoomRange,
        });
        this.stateChanged();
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
        const { zoom, effect, size, letter } = this.state;
        if (letter !== this.glyphLetter) {
            this.glyphLetter = letter;
            this.glyph = glyphSource(rasterizeLetter(letter, LIVE_GLYPH.maskResolution));
        }
        if (this.glyph !== this.textureGlyph || Number(size) !== this.texture.size) {
            this.texture = buildGlyphTexture(this.glyph, Number(size));
            this.textureGlyph = this.glyph;
        }
        this.slider.set(zoom);
        this.choices.effect.set(effect);
        this.choices.size.set(size);
        this.choices.letter.set(letter);
        this.labels[0].textContent = `bitmap ${size} × ${size}`;
        this.labels[1].textContent = `distance ${size} × ${size}`;
        const texel = texelPixels(this.parts.canvas.clientHeight || this.parts.canvas.height, zoom, Number(size));
        this.readout.textContent = `one texel spans ${formatFixed(1)(texel)} screen pixels · each texture ${Number(size) ** 2} bytes · ${describeEffect(effect)}`;
    }

    protected programSpec(): ProgramSpec {
        const feature = LIVE_GLYPH.effectDefines[this.state.effect];
        return { scene, defines: feature ? { [feature]: true } : {} };
    }

    protected override setup(gl: WebGL2RenderingContext): void {
        this.glTexture = gl.createTexture();
        this.uploaded = null;
    }

    protected draw(gl: WebGL2RenderingContext, program: Program, target: Target): void {
        gl.activeTexture(gl.TEXTURE0);
        gl.bindTexture(gl.TEXTURE_2D, this.glTexture);
        if (this.uploaded !== this.texture) {
            uploadGlyphTexture(gl, this.texture);
            this.uploaded = this.texture;
        }
        setUniforms(gl, program, { u_resolution: [target.width, target.height], u_center: this.view.center, u_zoom: this.state.zoom });
        gl.drawArrays(gl.TRIANGLES, 0, 3);
    }

    protected override drawFallback(context: CanvasRenderingContext2D, width: number, height: number): void {
        paintPixels(context, width, height, (fragCoord) => liveGlyphColor(fragCoord, [width, height], this.view, this.texture, this.state.effect));
    }
}
