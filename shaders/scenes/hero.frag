#version 300 es
// shaders/scenes/hero.frag — widgets/hero.ts (index.html): three shapes melting into one another
// above a glossy floor, all one distance function, lit with a soft shadow, ambient occlusion and a
// reflection that is simply a second march. Level 4 rebuilds it stage by stage. Twin: lib/scenes/hero.ts.
precision highp float;
#include "../sdf/sdSphere.glsl"
#include "../sdf/sdTorus.glsl"
#include "../sdf/sdBox.glsl"
#include "../sdf/sdPlane.glsl"
#include "../ops/opSmoothUnion.glsl"

uniform vec2 u_resolution;
uniform float u_time;
out vec4 fragColor;

const float PERIOD = 24.0;
const float TAU = 6.28318531;
const vec3 EYE = vec3(0.0, 0.55, 3.2);
const vec3 TARGET = vec3(0.0, -0.1, 0.0);
const float FOCAL = 2.3;
const float BLEND = 0.38;
const float FLOOR_HEIGHT = 0.72;

// A turn by angle a, counter-clockwise: rotation(a) * v.
mat2 rotation(float a) {
    float c = cos(a);
    float s = sin(a);
    return mat2(c, s, -s, c);
}

// Where the shapes are at this frame's time, set once in main() so map() spends no time on sines.
vec3 sphereCentre, torusCentre, boxCentre;
mat2 torusSpin, boxSpin;
float pixelAngle; // the angle one pixel spans, set in main() too
const float TORUS_TILT = 1.1;
const float BOX_TILT = 0.6;

// The three shapes ride a circle that breathes in and out, so they melt together and part again.
vec3 shapeCentre(float i, float phase) {
    float orbit = 0.52 + 0.28 * sin(2.0 * phase);
    float angle = phase + i * TAU / 3.0;
    return vec3(orbit * cos(angle), 0.08 + 0.14 * sin(2.0 * phase + 2.1 * i), orbit * sin(angle));
}

void placeShapes(float time) {
    float phase = TAU * time / PERIOD;
    sphereCentre = shapeCentre(0.0, phase);
    torusCentre = shapeCentre(1.0, phase);
    boxCentre = shapeCentre(2.0, phase);
    torusSpin = rotation(2.0 * phase);
    boxSpin = rotation(-3.0 * phase);
}

// Each shape's own distance (sphere, torus, box), before the blend.
vec3 shapeDistances(vec3 p) {
    float sphere = sdSphere(p - sphereCentre, 0.42);
    vec3 t = p - torusCentre;
    t.xz = torusSpin * t.xz;
    t.yz = rotation(TORUS_TILT) * t.yz;
    float torus = sdTorus(t, 0.36, 0.12);
    vec3 b = p - boxCentre;
    b.xz = boxSpin * b.xz;
    b.xy = rotation(BOX_TILT) * b.xy;
    float box = sdBox(b, vec3(0.27)) - 0.04;
    return vec3(sphere, torus, box);
}

// The blend, and around it a bounding sphere: every shape and its blend stays within
// GROUP_RADIUS of GROUP_CENTRE, so far from the group the distance to that sphere is a cheap
// bound (it never overestimates) and the three shapes need not be asked.
const vec3 GROUP_CENTRE = vec3(0.0, 0.08, 0.0);
const float GROUP_RADIUS = 1.6;

float shapes(vec3 p) {
    float bound = length(p - GROUP_CENTRE) - GROUP_RADIUS;
    if (bound > 0.3) return bound;
    vec3 d = shapeDistances(p);
    return opSmoothUnion(opSmoothUnion(d.x, d.y, BLEND), d.z, BLEND);
}

float map(vec3 p) {
    return min(shapes(p), sdPlane(p, vec3(0.0, 1.0, 0.0), FLOOR_HEIGHT));
}

#include "../march/raymarch.glsl"
#include "../camera/pinholeRay.glsl"
#include "../light/calcNormal.glsl"
#include "../light/softShadow.glsl"
#include "../light/ambientOcclusion.glsl"

const vec3 SUN_DIRECTION = normalize(vec3(-0.55, 0.72, 0.42));
const vec3 SUN = vec3(1.0, 0.72, 0.45) * 2.6;             // warm key light
const vec3 SKY = vec3(0.30, 0.45, 0.80) * 0.55;           // cool fill from above
const float SHADOW_K = 10.0;
const float SHADOW_TMIN = 0.02;
const float SHADOW_TMAX = 4.0; // past this the sun ray is above every shape

// How far above a hit a secondary ray starts, so it does not find the surface it leaves.
float surfaceOffset(float t) {
    return 2e-3 * (1.0 + t);
}

vec3 background(vec3 rd) {
    vec3 horizon = vec3(0.020, 0.013, 0.016);
    vec3 zenith = vec3(0.004, 0.005, 0.009);
    vec3 color = mix(horizon, zenith, smoothstep(-0.1, 0.25, rd.y));
    return color + vec3(0.25, 0.13, 0.05) * pow(max(dot(rd, SUN_DIRECTION), 0.0), 6.0) * 0.12;
}

// Which surface a hit belongs to: the nearer of the two parts of map().
bool onFloor(vec3 p) {
    return sdPlane(p, vec3(0.0, 1.0, 0.0), FLOOR_HEIGHT) < shapes(p);
}

// The colour a point wears: each shape its own, blended where they melt; the floor shows the
// shapes' distance field as faint contour rings, Level 1's picture lying on the ground.
vec3 albedo(vec3 p) {
    if (onFloor(p)) {
        float d = shapes(p);
        float ring = 1.0 - smoothstep(0.0, 0.05, abs(fract(d / 0.16 + 0.5) - 0.5));
        // Fade the rings before they get thinner than a pixel, where they would shimmer: a pixel
        // covers about pixelAngle·r²/height of floor at distance r from an eye at that height.
        float r = length(p - EYE);
        float footprint = pixelAngle * r * r / (EYE.y + FLOOR_HEIGHT);
        ring *= exp(-2.0 * d) * (1.0 - smoothstep(0.035, 0.07, footprint));
        return vec3(0.018, 0.020, 0.028) + vec3(0.30, 0.14, 0.05) * ring;
    }
    vec3 d = shapeDistances(p);
    vec3 weight = exp(-12.0 * (d - min(d.x, min(d.y, d.z))));
    vec3 color = mat3(vec3(0.95, 0.42, 0.20), vec3(0.92, 0.80, 0.62), vec3(0.25, 0.50, 0.95)) * weight;
    return color / (weight.x + weight.y + weight.z);
}

vec3 light(vec3 p, vec3 n, vec3 rd, float t, bool withShadows) {
    vec3 base = albedo(p);
    float diffuse = max(dot(n, SUN_DIRECTION), 0.0);
    float sunlight = diffuse;
    float openness = 1.0;
    if (withShadows) {
        if (diffuse > 0.0) sunlight *= softShadow(p + surfaceOffset(t) * n, SUN_DIRECTION, SHADOW_TMIN, SHADOW_TMAX, SHADOW_K);
        openness = ambientOcclusion(p, n);
    }
    float skyLight = (0.55 + 0.45 * n.y) * openness;
    float bounce = clamp(-n.y, 0.0, 1.0) * 0.25 * openness; // warm light thrown back up by the floor
    vec3 color = base * (SUN * sunlight + SKY * skyLight + vec3(0.3, 0.2, 0.12) * bounce);
    float highlight = pow(max(dot(reflect(rd, n), SUN_DIRECTION), 0.0), 40.0);
    return color + SUN * highlight * sunlight * 0.35;
}

// Fog: clear around the shapes, then far things sink into the background well before the march
// gives up on the grazing floor at the horizon.
vec3 fog(vec3 color, vec3 rd, float t) {
    float haze = max(t - 3.5, 0.0);
    return mix(background(rd), color, exp(-0.07 * haze * haze));
}

vec3 render(vec3 ro, vec3 rd) {
    March m = raymarch(ro, rd);
    if (m.status != MARCH_HIT) return background(rd);
    vec3 p = ro + m.t * rd;
    vec3 n = calcNormal(p, m.t);
    vec3 color = light(p, n, rd, m.t, true);
    // The reflection: a second march from the hit, along the mirrored ray, lit without shadows.
    vec3 rr = reflect(rd, n);
    vec3 ro2 = p + surfaceOffset(m.t) * n;
    vec3 mirrored = background(rr);
    bool isFloor = onFloor(p);
    // From the floor the mirrored ray rises, so it can only meet the shapes: if it passes wide of
    // their bounding sphere it sees the sky, and the march can be skipped.
    vec3 toGroup = GROUP_CENTRE - ro2;
    bool canHit = !isFloor || length(toGroup - max(dot(toGroup, rr), 0.0) * rr) < GROUP_RADIUS;
    if (canHit) {
        March r = raymarch(ro2, rr);
        if (r.status == MARCH_HIT) {
            vec3 q = ro2 + r.t * rr;
            mirrored = fog(light(q, calcNormal(q, m.t + r.t), rr, m.t + r.t, false), rr, r.t);
        }
    }
    float fresnel = 0.04 + 0.96 * pow(1.0 - max(dot(n, -rd), 0.0), 5.0);
    color += mirrored * fresnel * (isFloor ? 0.9 : 0.6);
    return fog(color, rd, m.t);
}

void main() {
    placeShapes(u_time);
    float shorter = min(u_resolution.x, u_resolution.y);
    pixelAngle = 2.0 / (shorter * FOCAL);
    vec2 uv = (2.0 * gl_FragCoord.xy - u_resolution) / shorter;
    vec3 rd = pinholeRay(TARGET - EYE, uv, FOCAL);
#ifdef RAW_OUTPUT
    // Test readback: the primary march (t, steps, status) and the sunlight its hit receives.
    March m = raymarch(EYE, rd);
    float sunlight = 0.0;
    if (m.status == MARCH_HIT) {
        vec3 p = EYE + m.t * rd;
        vec3 n = calcNormal(p, m.t);
        sunlight = softShadow(p + surfaceOffset(m.t) * n, SUN_DIRECTION, SHADOW_TMIN, SHADOW_TMAX, SHADOW_K);
    }
    fragColor = vec4(m.t, float(m.steps), float(m.status), sunlight);
#else
    vec3 color = render(EYE, rd);
    // Tone map (soft shoulder for the bright sun) and gamma: the display expects sRGB.
    color = 1.0 - exp(-1.2 * color);
    fragColor = vec4(pow(color, vec3(1.0 / 2.2)), 1.0);
#endif
}
