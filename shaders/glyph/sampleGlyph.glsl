// shaders/glyph/sampleGlyph.glsl — Level 5's live glyph: reading a glyph texture.
/* use: vec2 sampleGlyph(highp usampler2D glyph, vec2 uv) — both byte channels at uv (0–1 across the texture)
   as 0–1 values, each mixed from its four nearest texels as a linear texture filter does, indices clamped */
vec2 texelValue(highp usampler2D glyph, ivec2 texel) {
    return vec2(texelFetch(glyph, texel, 0).rg) / 255.0;
}

vec2 sampleGlyph(highp usampler2D glyph, vec2 uv) {
    // Integer bytes filtered by hand: a GPU's own conversion of 8-bit texels to floats may round
    // (llvmpipe's was seen an eighth of a level off), and this arithmetic is the twin's, exactly.
    ivec2 size = textureSize(glyph, 0);
    vec2 s = uv * vec2(size) - 0.5;
    vec2 base = floor(s);
    vec2 f = s - base;
    ivec2 a = clamp(ivec2(base), ivec2(0), size - 1);
    ivec2 b = clamp(ivec2(base) + 1, ivec2(0), size - 1);
    vec2 bottom = mix(texelValue(glyph, a), texelValue(glyph, ivec2(b.x, a.y)), f.x);
    vec2 top = mix(texelValue(glyph, ivec2(a.x, b.y)), texelValue(glyph, b), f.x);
    return mix(bottom, top, f.y);
}
