#version 300 es
// shaders/scenes/live-glyph.frag — widgets/live-glyph.ts (levels/5-worlds.html): one glyph texture
// magnified twice, the bitmap channel on the left and the distance channel on the right, with the
// same view; outline, glow and drop shadow come from the distance by thresholds.
// Twin: lib/scenes/live-glyph.ts.
precision highp float;
#include "../glyph/sampleGlyph.glsl"
#include "../glyph/glyphDistance.glsl"

uniform vec2 u_resolution;
uniform vec2 u_center;   // the texture point (0–1) at the middle of each panel
uniform float u_zoom;    // 1: the texture's height fills a panel's height
uniform highp usampler2D u_glyph; // two bytes a texel: distance, bitmap
out vec4 fragColor;

const vec3 BACKGROUND = vec3(0.11, 0.12, 0.15);
const vec3 INK = vec3(0.96, 0.95, 0.9);
const vec3 OUTLINE = vec3(0.32, 0.62, 0.98);
const float OUTLINE_WIDTH = 0.02;
const vec3 GLOW = vec3(0.98, 0.62, 0.28);
const float GLOW_RADIUS = 0.1;
const vec2 SHADOW_OFFSET = vec2(0.02, -0.025);
const float SHADOW_SOFTNESS = 0.02;

// How much of a pixel `pixel` wide lies inside the outline at distance d: one pixel of ramp at any zoom.
float edge(float d, float pixel) { return clamp(0.5 - d / pixel, 0.0, 1.0); }

void main() {
    float half_ = 0.5 * u_resolution.x;
    int panel = gl_FragCoord.x < half_ ? 0 : 1;
    vec2 local = gl_FragCoord.xy - vec2(float(panel) * half_, 0.0);
    float pixel = 1.0 / (u_resolution.y * u_zoom);
    vec2 uv = u_center + (local - 0.5 * vec2(half_, u_resolution.y)) * pixel;
    vec2 texel = sampleGlyph(u_glyph, uv);
    float d = glyphDistance(texel.r);
#ifdef RAW_OUTPUT
    fragColor = vec4(d, texel.g, float(panel), 1.0);
#else
    vec3 color = BACKGROUND;
    if (panel == 0) {
        color = mix(color, INK, texel.g);
    } else {
#ifdef EFFECT_GLOW
        float glow = 1.0 - clamp(d / GLOW_RADIUS, 0.0, 1.0);
        color = mix(color, GLOW, 0.85 * glow * glow);
#endif
#ifdef EFFECT_SHADOW
        float shadowD = glyphDistance(sampleGlyph(u_glyph, uv - SHADOW_OFFSET).r);
        color = mix(color, vec3(0.0), 0.8 * (1.0 - smoothstep(-SHADOW_SOFTNESS, SHADOW_SOFTNESS, shadowD)));
#endif
#ifdef EFFECT_OUTLINE
        color = mix(color, OUTLINE, edge(d - OUTLINE_WIDTH, pixel));
#endif
        color = mix(color, INK, edge(d, pixel));
    }
    // The texel grid fades in once a texel spans a dozen pixels: what one byte of texture covers.
    vec2 size = vec2(textureSize(u_glyph, 0));
    float texelPixels = u_resolution.y * u_zoom / size.y;
    vec2 toLine = abs(fract(uv * size + 0.5) - 0.5) * texelPixels;
    float line = 1.0 - smoothstep(0.5, 1.5, min(toLine.x, toLine.y));
    color = mix(color, vec3(1.0), 0.12 * smoothstep(12.0, 24.0, texelPixels) * line);
    if (abs(gl_FragCoord.x - half_) < 1.0) color = vec3(0.16, 0.18, 0.22); // the seam between the panels
    fragColor = vec4(color, 1.0);
#endif
}
