// shaders/glyph/glyphDistance.glsl — Level 5's live glyph: a distance byte back to a distance.
/* use: float glyphDistance(float encoded) — a filtered distance byte (0–1, 0.5 on the outline) in texture
   widths, negative inside; the byte holds ±GLYPH_SPREAD, farther is clamped (twin: lib/glyph/glyph-texture.ts) */
const float GLYPH_SPREAD = 0.125;

float glyphDistance(float encoded) {
    return (0.5 - encoded) * 2.0 * GLYPH_SPREAD;
}
