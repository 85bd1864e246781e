// shaders/glyph/sampleGlyph.glsl — Level 5's live glyph: reading a glyph texture.
/* use: vec2 sampleGlyph(sampler2D glyph, vec2 uv) — both channels at uv (0–1 across the texture),
   each mixed from its four nearest texels as a linear texture filter does, indices clamped at the edges */
vec2 sampleGlyph(sampler2D glyph, vec2 uv) {
    // Filtered by hand with texelFetch: the same arithmetic on every GPU, and the twin's arithmetic.
    ivec2 size = textureSize(glyph, 0);
    vec2 s = uv * vec2(size) - 0.5;
    vec2 base = floor(s);
    vec2 f = s - base;
    ivec2 a = clamp(ivec2(base), ivec2(0), size - 1);
    ivec2 b = clamp(ivec2(base) + 1, ivec2(0), size - 1);
    vec2 bottom = mix(texelFetch(glyph, a, 0).rg, texelFetch(glyph, ivec2(b.x, a.y), 0).rg, f.x);
    vec2 top = mix(texelFetch(glyph, ivec2(a.x, b.y), 0).rg, texelFetch(glyph, b, 0).rg, f.x);
    return mix(bottom, top, f.y);
}
