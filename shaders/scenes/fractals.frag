#version 300 es
// shaders/scenes/fractals.frag — widgets/fractals.ts (levels/5-worlds.html): the Mandelbulb or
// (FRACTAL_MENGER) the Menger sponge, marched per pixel inside a bounding volume (BOUNDING_VOLUME)
// and lit with a key light, a sky fill and ambient occlusion. Twin: lib/scenes/fractals.ts.
precision highp float;
#include "../sdf/sdBox.glsl"
#include "../sdf/sdMandelbulb.glsl"
#include "../sdf/sdMenger.glsl"

uniform vec2 u_resolution;
uniform vec3 u_eye;
uniform float u_power;
uniform int u_iterations;
out vec4 fragColor;

const float FOCAL = 1.8;
const float BOUNDING_MARGIN = 0.1;

// Outside this radius the bulb has no surface (see mandelbulbRadius in the twin).
float mandelbulbRadius(float power) {
    return min(MANDELBULB_BAILOUT, pow(2.0, 1.0 / max(power - 1.0, 1e-3)));
}

float fractal(vec3 p) {
#ifdef FRACTAL_MENGER
    return sdMenger(p, u_iterations);
#else
    return sdMandelbulb(p, u_power, u_iterations);
#endif
}

float map(vec3 p) {
#ifdef BOUNDING_VOLUME
    // Far from the volume its own distance is a bound, and the costly fractal need not be asked.
#ifdef FRACTAL_MENGER
    float bound = sdBox(p, vec3(1.0));
#else
    float bound = length(p) - mandelbulbRadius(u_power);
#endif
    if (bound > BOUNDING_MARGIN) return bound;
#endif
    return fractal(p);
}

#include "../march/raymarch.glsl"
#include "../camera/pinholeRay.glsl"
#include "../light/calcNormal.glsl"
#include "../light/ambientOcclusion.glsl"
#ifdef STEP_COST_VIEW
#include "../color/viridis.glsl"
#endif

const vec3 KEY_DIRECTION = normalize(vec3(0.6, 0.8, 0.35));
const vec3 KEY = vec3(1.0, 0.78, 0.55) * 1.9;
const vec3 SKY = vec3(0.32, 0.45, 0.75) * 0.7;
const vec3 OUT_OF_STEPS = vec3(1.0, 0.36, 0.2);

vec3 background(vec2 uv) {
    return mix(vec3(0.018, 0.02, 0.03), vec3(0.05, 0.055, 0.08), 0.5 + 0.5 * uv.y) * (1.0 - 0.25 * dot(uv, uv) / 4.0);
}

// The surface's colour: warm near the core, cool at the outer reach of the fractal.
vec3 albedo(vec3 p) {
    return mix(vec3(0.95, 0.55, 0.28), vec3(0.35, 0.55, 0.95), smoothstep(0.6, 1.2, length(p)));
}

vec3 shade(vec3 p, vec3 n) {
    float diffuse = max(dot(n, KEY_DIRECTION), 0.0);
    float openness = ambientOcclusion(p, n);
    vec3 light = KEY * diffuse * (0.35 + 0.65 * openness) + SKY * (0.6 + 0.4 * n.y) * openness;
    return albedo(p) * light;
}

void main() {
    float shorter = min(u_resolution.x, u_resolution.y);
    vec2 uv = (2.0 * gl_FragCoord.xy - u_resolution) / shorter;
    March m = raymarch(u_eye, pinholeRay(-u_eye, uv, FOCAL));
#ifdef RAW_OUTPUT
    fragColor = vec4(m.t, float(m.steps), float(m.status), 0.0);
#else
#ifdef STEP_COST_VIEW
    vec3 color = viridis(float(m.steps) / float(MAX_STEPS));
#else
    vec3 color = background(uv);
    if (m.status == MARCH_OUT_OF_STEPS) color = OUT_OF_STEPS;
    if (m.status == MARCH_HIT) {
        vec3 p = u_eye + m.t * pinholeRay(-u_eye, uv, FOCAL);
        color = shade(p, calcNormal(p, m.t));
        // Tone map and gamma: the display expects sRGB.
        color = pow(1.0 - exp(-1.3 * color), vec3(1.0 / 2.2));
    }
#endif
    fragColor = vec4(color, 1.0);
#endif
}
