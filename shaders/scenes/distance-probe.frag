#version 300 es
// shaders/scenes/distance-probe.frag — widgets/distance-probe.ts (levels/1-distance.html): a circle's
// field with a probe, its yellow ruler to the nearest boundary point, and its level set as a faint
// ring. Twin: lib/scenes/distance-probe.ts.
precision highp float;
#include "../common/planePoint.glsl"
#include "../sdf/sdCircle.glsl"
#include "../sdf/sdSegment.glsl"
#include "../color/distanceColor.glsl"
#include "../draw/drawHandle.glsl"

uniform vec2 u_resolution;
uniform float u_radius;
uniform vec2 u_probe;
uniform vec2 u_nearest; // from the twin: the circle's point nearest the probe
uniform int u_ringed;   // 0 while the canvas has focus, else -1
out vec4 fragColor;

const float HALF_HEIGHT = 1.2;
const vec3 RULER = vec3(0.98, 0.84, 0.35);

float map(vec2 p) {
    return sdCircle(p, u_radius);
}

void main() {
    vec2 p = planePoint(gl_FragCoord.xy, u_resolution, HALF_HEIGHT);
    float pixel = 2.0 * HALF_HEIGHT / u_resolution.y;
    float d = map(p);
#ifdef RAW_OUTPUT
    fragColor = vec4(d, 0.0, 0.0, 1.0);
#else
    vec3 color = distanceColor(d, pixel);
    // The probe's level set: every point where the field has the probe's value.
    color = drawLine(color, vec4(1.0, 1.0, 1.0, 0.5), abs(d - map(u_probe)), 0.5 * pixel, pixel);
    color = drawLine(color, vec4(RULER, 1.0), sdSegment(p, u_probe, u_nearest), pixel, pixel);
    color = drawLine(color, vec4(RULER, 1.0), length(p - u_nearest), 3.5 * pixel, pixel);
    color = drawHandle(color, p, u_probe, pixel, u_ringed == 0);
    fragColor = vec4(color, 1.0);
#endif
}
