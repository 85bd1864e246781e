// shaders/draw/drawHandle.glsl — Levels 1–2: a point the reader can drag, ringed when it is selected.
/* use: vec3 drawHandle(vec3 color, vec2 p, vec2 centre, float pixel, bool selected) — a white dot with a
   dark rim, six pixels across whatever the zoom, and a white ring round it while selected */
#include "drawLine.glsl"

vec3 drawHandle(vec3 color, vec2 p, vec2 centre, float pixel, bool selected) {
    float r = length(p - centre);
    color = drawLine(color, vec4(0.05, 0.06, 0.08, 0.9), r, 7.0 * pixel, pixel);
    color = drawLine(color, vec4(1.0), r, 5.0 * pixel, pixel);
    if (selected) color = drawLine(color, vec4(1.0), abs(r - 11.0 * pixel), 1.0 * pixel, pixel);
    return color;
}
