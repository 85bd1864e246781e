#version 300 es
// shaders/scenes/look-at-camera.frag — widgets/look-at-camera.ts (levels/4-light.html): a sphere and
// a box on a ground plane, seen by a camera that orbits a target and looks at it through lookAt,
// lit by one distant light (Lambert) and a little ambient; a soft ring marks the pixel whose ray the
// outside view shows. Twin: lib/scenes/look-at-camera.ts.
precision highp float;
#include "../sdf/sdPlane.glsl"
#include "../sdf/sdSphere.glsl"
#include "../sdf/sdBox.glsl"
#include "../ops/opUnion.glsl"

uniform vec2 u_resolution;
uniform vec3 u_eye;
uniform vec3 u_target;
uniform float u_focal;
uniform vec2 u_picked;  // the highlighted pixel, in screen coordinates
out vec4 fragColor;

const vec3 SPHERE_CENTRE = vec3(-0.35, 0.5, 0.0);
const vec3 BOX_CENTRE = vec3(0.75, 0.35, 0.3);
const vec3 BOX_HALF = vec3(0.35);
const vec3 TO_LIGHT = vec3(0.48, 0.8, 0.36);  // unit length
const vec3 MARKER = vec3(0.49, 1.0, 0.66);     // the outside view's colour for the highlighted ray

float sdGround(vec3 p) { return sdPlane(p, vec3(0.0, 1.0, 0.0), 0.0); }
float sdBall(vec3 p) { return sdSphere(p - SPHERE_CENTRE, 0.5); }
float sdBlock(vec3 p) { return sdBox(p - BOX_CENTRE, BOX_HALF); }

float map(vec3 p) {
    return opUnion(sdGround(p), opUnion(sdBall(p), sdBlock(p)));
}

#include "../march/raymarch.glsl"
#include "../light/calcNormal.glsl"
#include "../camera/lookAt.glsl"

// Each surface its own colour; the ground a checkerboard of metre squares, so the orbit reads.
vec3 albedo(vec3 p) {
    float ground = sdGround(p), ball = sdBall(p), block = sdBlock(p);
    if (ball <= ground && ball <= block) return vec3(0.95, 0.55, 0.3);
    if (block <= ground) return vec3(0.35, 0.6, 0.95);
    return mod(floor(p.x) + floor(p.z), 2.0) < 1.0 ? vec3(0.62) : vec3(0.42);
}

void main() {
    float shorter = min(u_resolution.x, u_resolution.y);
    vec2 uv = (2.0 * gl_FragCoord.xy - u_resolution) / shorter;
    vec3 rd = normalize(lookAt(u_eye, u_target, vec3(0.0, 1.0, 0.0)) * vec3(uv, u_focal));
    March m = raymarch(u_eye, rd);
    vec3 p = u_eye + m.t * rd;
    float lambert = m.status == MARCH_HIT ? max(dot(calcNormal(p, m.t), TO_LIGHT), 0.0) : 0.0;
#ifdef RAW_OUTPUT
    fragColor = vec4(m.t, float(m.steps), float(m.status), lambert);
#else
    vec3 sky = mix(vec3(0.16, 0.2, 0.27), vec3(0.05, 0.06, 0.09), clamp(rd.y * 2.0, 0.0, 1.0));
    vec3 color = m.status == MARCH_HIT ? albedo(p) * (0.18 + 0.82 * lambert) : sky;
    float ring = abs(0.5 * length(uv - u_picked) * shorter - 7.0);
    color = mix(color, MARKER, 0.9 * (1.0 - smoothstep(0.5, 2.5, ring)));
    fragColor = vec4(color, 1.0);
#endif
}
