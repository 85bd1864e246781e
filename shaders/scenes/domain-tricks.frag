#version 300 es
// shaders/scenes/domain-tricks.frag — widgets/domain-tricks.ts (levels/2-algebra.html): a shape
// evaluated at a repeated, mirrored or waved point; GRADIENT_VIEW paints |∇f| instead of the field,
// orange where a trick has broken the Lipschitz promise. Twin: lib/scenes/domain-tricks.ts.
precision highp float;
#include "../common/planePoint.glsl"
#include "../sdf/sdCircle.glsl"
#include "../sdf/sdBox2.glsl"
#include "../ops/opRepeat.glsl"
#include "../ops/opMirror.glsl"
#include "../ops/opWave.glsl"
#include "../color/distanceColor.glsl"
#include "../draw/drawLine.glsl"

uniform vec2 u_resolution;
uniform int u_trick;      // 0 repeat, 1 mirror, 2 wave
uniform float u_shift;    // the circle's place in its cell (repeat)
uniform float u_offset;   // the circle's distance from the mirror (mirror)
uniform float u_amplitude;
uniform float u_scale;    // the wave field is divided by this: 1, or its Lipschitz constant
out vec4 fragColor;

const float HALF_HEIGHT = 1.2;

float map(vec2 p) {
    if (u_trick == 0) return sdCircle(opRepeat(p, vec2(0.8)) - vec2(u_shift, 0.0), 0.22);
    if (u_trick == 1) return sdCircle(opMirror(p) - vec2(u_offset, 0.1), 0.45);
    return sdBox2(opWave(p, u_amplitude, 4.0), vec2(2.2, 0.15)) / u_scale;
}

#include "../analysis/gradientLength2.glsl"
#ifdef GRADIENT_VIEW
#include "../color/gradientColor.glsl"
#endif

void main() {
    vec2 p = planePoint(gl_FragCoord.xy, u_resolution, HALF_HEIGHT);
    float pixel = 2.0 * HALF_HEIGHT / u_resolution.y;
    float d = map(p);
#ifdef RAW_OUTPUT
    fragColor = vec4(d, gradientLength2(p, pixel), 0.0, 1.0);
#else
#ifdef GRADIENT_VIEW
    vec3 color = gradientColor(gradientLength2(p, pixel));
    color = drawLine(color, vec4(1.0), abs(d), 0.6 * pixel, pixel);
#else
    vec3 color = distanceColor(d, pixel);
#endif
    // The mirror's axis, or the repeat's cell borders, faintly.
    vec4 guide = vec4(1.0, 1.0, 1.0, 0.25);
    if (u_trick == 0) color = drawLine(color, guide, abs(abs(opRepeat(p, vec2(0.8)).x) - 0.4), 0.5 * pixel, pixel);
    if (u_trick == 0) color = drawLine(color, guide, abs(abs(opRepeat(p, vec2(0.8)).y) - 0.4), 0.5 * pixel, pixel);
    if (u_trick == 1) color = drawLine(color, guide, abs(p.x), 0.5 * pixel, pixel);
    fragColor = vec4(color, 1.0);
#endif
}
