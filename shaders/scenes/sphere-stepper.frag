#version 300 es
// shaders/scenes/sphere-stepper.frag — widgets/sphere-stepper.ts (levels/3-march.html): Level 3's
// scene cut by a slice plane, painted as a Level-1 distance picture, and the reader's ray marched
// by the library's 2D raymarch() with its end point ringed. Twin: lib/scenes/sphere-stepper.ts.
precision highp float;
#include "../fields/blobFieldSwitched.glsl"

uniform vec2 u_resolution;
// The slice plane: 2D point q is the 3D point u_planeOrigin + q.x·u_planeX + q.y·u_planeY.
uniform vec3 u_planeOrigin;
uniform vec3 u_planeX;
uniform vec3 u_planeY;
// The reader's ray, in the plane's 2D coordinates; u_rayDir has length 1.
uniform vec2 u_rayOrigin;
uniform vec2 u_rayDir;
// 1 once the march is shown to its end: before that, the end ring would give the answer away.
uniform float u_showEnd;
out vec4 fragColor;

const vec2 VIEW_CENTRE = vec2(-0.25, 0.0);
const float VIEW_HALF_HEIGHT = 1.1;

// In the horizontal plane y = 0.2 every sphere's formula is its circle's: the blob's slice, with
// first light's field switch, so both figures march one field.
float map(vec2 q) {
    return blobFieldSwitched(u_planeOrigin + q.x * u_planeX + q.y * u_planeY);
}

#include "../march/raymarch2.glsl"
#include "../color/distanceColor.glsl"
#include "../analysis/gradientLength2.glsl"

// Where the blend's necks flatten the field (|∇f| < 1), lines as thin in f would swell on screen:
// scaling the pixel by |∇f| inks them at a constant width in f / |∇f|, about one pixel everywhere.
const float MIN_GRADIENT = 0.05;

const vec3 END_POINT = vec3(0.45, 1.0, 0.62);

void main() {
    float shorter = min(u_resolution.x, u_resolution.y);
    float pixel = 2.0 * VIEW_HALF_HEIGHT / shorter;
    vec2 q = VIEW_CENTRE + (gl_FragCoord.xy - 0.5 * u_resolution) * pixel;
    March m = raymarch(u_rayOrigin, u_rayDir);
#ifdef RAW_OUTPUT
    // Test readback: the field under the pixel, and the GPU's own march of the reader's ray.
    fragColor = vec4(map(q), m.t, float(m.steps), float(m.status));
#else
    vec3 color = distanceColor(map(q), pixel * max(gradientLength2(q, pixel), MIN_GRADIENT));
    // The GPU's end point: a green ring the twin's yellow circles must end inside.
    float ring = abs(length(q - (u_rayOrigin + m.t * u_rayDir)) - 4.0 * pixel);
    color = mix(color, END_POINT, u_showEnd * (1.0 - smoothstep(0.6 * pixel, 1.6 * pixel, ring)));
    fragColor = vec4(color, 1.0);
#endif
}
