#version 300 es
// shaders/scenes/reflections.frag — widgets/reflections.ts (levels/5-worlds.html): a mirror sphere
// among marched shapes on a glossy floor; at each hit the ray goes on along reflect(rd, n), up to
// u_bounces times (a loop: shaders have no recursion). SPHERE_TRACED finds the sphere by its
// quadratic and marches only the rest; COST_OUTPUT writes each bounce's evaluations. Twin: lib/scenes/reflections.ts.
precision highp float;
#include "../sdf/sdSphere.glsl"
#include "../sdf/sdTorus.glsl"
#include "../sdf/sdBox.glsl"
#include "../sdf/sdPlane.glsl"
#include "../trace/traceSphere.glsl"

uniform vec2 u_resolution;
uniform int u_bounces;
uniform float u_offset;
out vec4 fragColor;

const vec3 EYE = vec3(0.0, 0.55, 3.6);
const vec3 TARGET = vec3(0.0, -0.05, 0.0);
const float FOCAL = 2.0;
const vec3 MIRROR_CENTRE = vec3(0.0, 0.1, 0.0);
const float MIRROR_RADIUS = 0.6;
const float FLOOR_HEIGHT = 0.5;
const vec3 TORUS_CENTRE = vec3(-1.35, -0.28, 0.35);
const vec3 BOX_CENTRE = vec3(1.3, -0.2, 0.3);
const vec3 BALL_CENTRE = vec3(0.45, -0.3, 1.05);

// The marched part of the scene, one distance each: floor, torus, box, small ball.
vec4 shapeDistances(vec3 p) {
    return vec4(
        sdPlane(p, vec3(0.0, 1.0, 0.0), FLOOR_HEIGHT),
        sdTorus(p - TORUS_CENTRE, 0.34, 0.13),
        sdBox(p - BOX_CENTRE, vec3(0.26)) - 0.04,
        sdSphere(p - BALL_CENTRE, 0.2));
}

float map(vec3 p) {
    vec4 d = shapeDistances(p);
    float marched = min(min(d.x, d.y), min(d.z, d.w));
#ifdef SPHERE_TRACED
    return marched;
#else
    return min(marched, sdSphere(p - MIRROR_CENTRE, MIRROR_RADIUS));
#endif
}

// Each march's far limit is this ray's: the knob's, or the traced sphere's t when that is nearer,
// so a ray bound for the sphere stops marching where the quadratic already found it.
const float SCENE_FAR = FAR_LIMIT;
float rayFar = SCENE_FAR;
#undef FAR_LIMIT
#define FAR_LIMIT rayFar
// How far the ray has come before this segment: a bounce's hit test is the band of the whole path.
float rayTravelled = 0.0;
#define MARCH_TRAVELLED rayTravelled
#include "../march/raymarch.glsl"
#include "../camera/pinholeRay.glsl"
#include "../light/calcNormal.glsl"

// What one segment of a ray met: where, which surface (0 floor, 1 torus, 2 box, 3 ball, 4 the
// mirror sphere, −1 nothing), its normal, and the evaluations of map() it cost.
struct Hit {
    float t;
    int surface;
    vec3 n;
    float evaluations;
};

Hit castRay(vec3 ro, vec3 rd) {
    rayFar = SCENE_FAR;
#ifdef SPHERE_TRACED
    float traced = traceSphere(ro, rd, MIRROR_CENTRE, MIRROR_RADIUS, 0.0);
    if (traced >= 0.0) rayFar = min(rayFar, traced);
#endif
    March m = raymarch(ro, rd);
    if (m.status == MARCH_HIT) {
        vec3 p = ro + m.t * rd;
        vec4 d = shapeDistances(p);
        float nearest = min(min(d.x, d.y), min(d.z, d.w));
        int surface = d.x == nearest ? 0 : d.y == nearest ? 1 : d.z == nearest ? 2 : 3;
        if (sdSphere(p - MIRROR_CENTRE, MIRROR_RADIUS) < nearest) surface = 4;
        // The normal asks the field four more times.
        return Hit(m.t, surface, calcNormal(p, m.t), float(m.steps + 4));
    }
#ifdef SPHERE_TRACED
    if (traced >= 0.0) return Hit(traced, 4, normalize(ro + traced * rd - MIRROR_CENTRE), float(m.steps));
#endif
    return Hit(m.t, -1, vec3(0.0), float(m.steps));
}

const vec3 KEY_DIRECTION = normalize(vec3(-0.5, 0.8, 0.45));
const vec3 KEY = vec3(1.0, 0.8, 0.6) * 1.6;
const vec3 SKY = vec3(0.3, 0.42, 0.7) * 0.6;

vec3 sky(vec3 rd) {
    return mix(vec3(0.03, 0.025, 0.03), vec3(0.12, 0.16, 0.28), smoothstep(-0.2, 0.6, rd.y));
}

vec3 albedo(int surface, vec3 p) {
    if (surface == 0) {
        // Far squares fade to their mean before they are smaller than a pixel, where they would shimmer.
        float check = mod(floor(p.x * 2.0) + floor(p.z * 2.0), 2.0) < 1.0 ? 0.55 : 0.12;
        return vec3(mix(check, 0.335, smoothstep(3.0, 7.0, length(p - EYE))));
    }
    if (surface == 1) return vec3(0.95, 0.45, 0.2);
    if (surface == 2) return vec3(0.25, 0.5, 0.95);
    if (surface == 3) return vec3(0.95, 0.8, 0.35);
    return vec3(0.9, 0.92, 0.95);
}

// How much of the light a surface passes on along its reflected ray.
float reflectivity(int surface) {
    return surface == 4 ? 0.85 : surface == 0 ? 0.35 : 0.2;
}

vec3 lit(int surface, vec3 p, vec3 n) {
    float diffuse = max(dot(n, KEY_DIRECTION), 0.0);
    return albedo(surface, p) * (KEY * diffuse + SKY * (0.55 + 0.45 * n.y));
}

void main() {
    float shorter = min(u_resolution.x, u_resolution.y);
    vec2 uv = (2.0 * gl_FragCoord.xy - u_resolution) / shorter;
    vec3 ro = EYE;
    vec3 rd = pinholeRay(TARGET - EYE, uv, FOCAL);
    vec3 color = vec3(0.0);
    vec3 throughput = vec3(1.0);
    vec4 cost = vec4(0.0);
    for (int bounce = 0; bounce <= 3; bounce++) {
        if (bounce > u_bounces) break;
        Hit h = castRay(ro, rd);
        cost[bounce] = h.evaluations;
        if (h.surface < 0) {
            color += throughput * sky(rd);
            break;
        }
        vec3 p = ro + h.t * rd;
        float k = bounce < u_bounces ? reflectivity(h.surface) : 0.0;
        color += throughput * (1.0 - k) * lit(h.surface, p, h.n);
        throughput *= k * albedo(h.surface, p);
        // March again from the hit, lifted off the surface so the new ray does not find it at once:
        // u_offset surface bands, the band being ε times the path so far, within which the hit lies.
        rayTravelled += h.t;
        ro = p + u_offset * SURFACE_EPSILON * rayTravelled * h.n;
        rd = reflect(rd, h.n);
    }
#ifdef COST_OUTPUT
    fragColor = cost;
#else
    color = 1.0 - exp(-1.3 * color);
    fragColor = vec4(pow(color, vec3(1.0 / 2.2)), 1.0);
#endif
}
