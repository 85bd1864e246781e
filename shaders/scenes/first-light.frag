#version 300 es
// shaders/scenes/first-light.frag — widgets/first-light.ts (levels/3-march.html): Level 3's scene
// in 3D, one march per pixel from the stepper's camera: white where a ray hits, black where it
// escapes, orange-red where it ran out of steps. Twin: lib/scenes/first-light.ts.
precision highp float;
#include "../fields/blobFieldSwitched.glsl"

uniform vec2 u_resolution;
uniform vec3 u_eye;
uniform vec3 u_forward;
// The pixel whose ray the stepper shows, in screen coordinates (the centre until one is picked).
uniform vec2 u_picked;
out vec4 fragColor;

const float FOCAL = 1.8;

float map(vec3 p) {
    return blobFieldSwitched(p);
}

#include "../march/raymarch.glsl"
#include "../camera/pinholeRay.glsl"
#ifdef STEP_COST_VIEW
#include "../color/viridis.glsl"
#endif

const vec3 OUT_OF_STEPS = vec3(1.0, 0.36, 0.2);
const vec3 MARKER = vec3(0.45, 1.0, 0.62);

void main() {
    float shorter = min(u_resolution.x, u_resolution.y);
    vec2 uv = (2.0 * gl_FragCoord.xy - u_resolution) / shorter;
    March m = raymarch(u_eye, pinholeRay(u_forward, uv, FOCAL));
#ifdef RAW_OUTPUT
    fragColor = vec4(m.t, float(m.steps), float(m.status), 0.0);
#else
#ifdef STEP_COST_VIEW
    vec3 color = viridis(float(m.steps) / float(MAX_STEPS));
#else
    vec3 color = m.status == MARCH_HIT ? vec3(1.0) : m.status == MARCH_MISS ? vec3(0.0) : OUT_OF_STEPS;
#endif
    // A soft ring, 8 pixels across, around the pixel whose ray the stepper shows.
    float ring = abs(0.5 * length(uv - u_picked) * shorter - 8.0);
    color = mix(color, MARKER, 0.9 * (1.0 - smoothstep(0.5, 3.0, ring)));
    fragColor = vec4(color, 1.0);
#endif
}
