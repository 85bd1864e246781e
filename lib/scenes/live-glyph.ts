// Twin of shaders/scenes/live-glyph.frag (Level 5): one glyph texture magnified twice, its bitmap
// on the left and its distance on the right, with the same view, and the effects drawn from the
// distance. Also the one mapping between the reader's pointer and texture coordinates.
import { type GlyphTexture, glyphDistance, sampleGlyph } from '../glyph/glyph-texture.ts';
import { type Rgb, fract, mixRgb, smoothstep } from '../color.ts';
import { formatFixed } from '../format.ts';
import type { Schema } from '../state.ts';
import type { Vec2 } from '../vec.ts';

export const GLYPH_EFFECTS = ['plain', 'outline', 'glow', 'shadow'] as const;
export type GlyphEffect = (typeof GLYPH_EFFECTS)[number];

export const LIVE_GLYPH = {
    zoomRange: [1, 24] as const,
    sizes: ['16', '32', '64', '128'] as const,
    letters: ['g', 'R', '&'] as const,
    /** The mask each letter is drawn into before it is reduced to a texture. */
    maskResolution: 512,
    /** The define that switches each effect's lines into the shader. */
    effectDefines: { plain: null, outline: 'EFFECT_OUTLINE', glow: 'EFFECT_GLOW', shadow: 'EFFECT_SHADOW' } as Record<GlyphEffect, string | null>,
};

const fixed1 = formatFixed(1);

/** The widget's state: the view (zoom, and the texture point at each panel's centre), the effect, the texture's size and the letter. */
export const LIVE_GLYPH_SCHEMA = {
    zoom: {
        kind: 'number', min: LIVE_GLYPH.zoomRange[0], max: LIVE_GLYPH.zoomRange[1], default: 1.25,
        label: 'zoom', description: 'magnification of both textures', step: 0.01, scale: 'log', format: (zoom: number) => `${fixed1(zoom)}×`,
    },
    cx: { kind: 'number', min: 0, max: 1, default: 0.5 },
    cy: { kind: 'number', min: 0, max: 1, default: 0.5 },
    effect: { kind: 'choice', options: GLYPH_EFFECTS, default: 'plain' as GlyphEffect, label: 'effect' },
    size: {
        kind: 'choice', options: LIVE_GLYPH.sizes, default: '64' as (typeof LIVE_GLYPH.sizes)[number], label: 'texture size',
        optionLabels: { 16: '16²', 32: '32²', 64: '64²', 128: '128²' },
    },
    letter: { kind: 'choice', options: LIVE_GLYPH.letters, default: 'g' as (typeof LIVE_GLYPH.letters)[number], label: 'letter' },
} satisfies Schema;

export type GlyphView = { center: Vec2; zoom: number };

const BACKGROUND: Rgb = [0.11, 0.12, 0.15];
const INK: Rgb = [0.96, 0.95, 0.9];
const OUTLINE: Rgb = [0.32, 0.62, 0.98];
const OUTLINE_WIDTH = 0.02;
const GLOW: Rgb = [0.98, 0.62, 0.28];
const GLOW_RADIUS = 0.1;
const SHADOW_OFFSET: Vec2 = [0.02, -0.025];
const SHADOW_SOFTNESS = 0.02;

/** Which panel a pixel is in (0 bitmap, 1 distance), the texture point it shows, and one pixel's size in texture widths. */
export function glyphPixel(fragCoord: Vec2, resolution: Vec2, view: GlyphView): { panel: 0 | 1; uv: Vec2; pixel: number } {
    const half = 0.5 * resolution[0];
    const panel = fragCoord[0] < half ? 0 : 1;
    const pixel = 1 / (resolution[1] * view.zoom);
    const local: Vec2 = [fragCoord[0] - panel * half, fragCoord[1]];
    const uv: Vec2 = [view.center[0] + (local[0] - 0.5 * half) * pixel, view.center[1] + (local[1] - 0.5 * resolution[1]) * pixel];
    return { panel, uv, pixel };
}

function edge(d: number, pixel: number): number {
    return Math.min(1, Math.max(0, 0.5 - d / pixel));
}

/** The picture's colour at a pixel centre, as the shader paints it with `effect` compiled in. */
export function liveGlyphColor(fragCoord: Vec2, resolution: Vec2, view: GlyphView, texture: GlyphTexture, effect: GlyphEffect): Rgb {
    const { panel, uv, pixel } = glyphPixel(fragCoord, resolution, view);
    const [encoded, coverage] = sampleGlyph(texture, uv);
    const d = glyphDistance(encoded);
    let color = BACKGROUND;
    if (panel === 0) {
        color = mixRgb(color, INK, coverage);
    } else {
        if (effect === 'glow') {
            const glow = 1 - Math.min(1, Math.max(0, d / GLOW_RADIUS));
            color = mixRgb(color, GLOW, 0.85 * glow * glow);
        }
        if (effect === 'shadow') {
            const shadowD = glyphDistance(sampleGlyph(texture, [uv[0] - SHADOW_OFFSET[0], uv[1] - SHADOW_OFFSET[1]])[0]);
            color = mixRgb(color, [0, 0, 0], 0.8 * (1 - smoothstep(-SHADOW_SOFTNESS, SHADOW_SOFTNESS, shadowD)));
        }
        if (effect === 'outline') color = mixRgb(color, OUTLINE, edge(d - OUTLINE_WIDTH, pixel));
        color = mixRgb(color, INK, edge(d, pixel));
    }
    const texel = texelPixels(resolution[1], view.zoom, texture.size);
    const toLine = Math.min(...uv.map((u) => Math.abs(fract(u * texture.size + 0.5) - 0.5) * texel));
    const line = 1 - smoothstep(0.5, 1.5, toLine);
    color = mixRgb(color, [1, 1, 1], 0.12 * smoothstep(12, 24, texel) * line);
    return Math.abs(fragCoord[0] - 0.5 * resolution[0]) < 1 ? [0.16, 0.18, 0.22] : color;
}

/** How many screen pixels one texel spans in a canvas `height` pixels tall. */
export function texelPixels(height: number, zoom: number, size: number): number {
    return (height * zoom) / size;
}

/** Which panel a pointer `x` CSS pixels from the canvas's left edge is over (0 bitmap, 1 distance). */
export function panelAt(x: number, cssWidth: number): 0 | 1 {
    return x < 0.5 * cssWidth ? 0 : 1;
}

/**
 * The texture point under a pointer at `offset` CSS pixels from the canvas's top-left corner, as seen
 * in `panel` (by default the one it is over; a pinch keeps its first finger's panel for both).
 */
export function pointerToGlyph(offset: Vec2, cssSize: Vec2, view: GlyphView, panel = panelAt(offset[0], cssSize[0])): Vec2 {
    const half = 0.5 * cssSize[0];
    const scale = 1 / (cssSize[1] * view.zoom);
    return [view.center[0] + (offset[0] - panel * half - 0.5 * half) * scale, view.center[1] - (offset[1] - 0.5 * cssSize[1]) * scale];
}

/** The view zoomed to `zoom` with the texture point `anchor` kept under the same spot of the screen. */
export function zoomAbout(view: GlyphView, anchor: Vec2, zoom: number): GlyphView {
    const keep = view.zoom / zoom;
    return { zoom, center: [anchor[0] + (view.center[0] - anchor[0]) * keep, anchor[1] + (view.center[1] - anchor[1]) * keep] };
}

/** What the chosen effect reads from the distance d (in texture widths), for the readout. */
export function describeEffect(effect: GlyphEffect): string {
    switch (effect) {
        case 'plain': return 'ink where d < 0';
        case 'outline': return `ink where d < 0, blue where 0 < d < ${OUTLINE_WIDTH}`;
        case 'glow': return `orange fading out from d = 0 to d = ${GLOW_RADIUS}`;
        case 'shadow': return `ink over a shadow: d read again ${SHADOW_OFFSET[0]} right and ${-SHADOW_OFFSET[1]} down, softened over ±${SHADOW_SOFTNESS}`;
    }
}
