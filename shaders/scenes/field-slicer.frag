#version 300 es
// shaders/scenes/field-slicer.frag — widgets/field-slicer.ts (levels/3-march.html): the field
// length(p) − 0.7 cut by the plane z = u_sliceZ. One panel shows the cut in 3D, the other the slice
// as a Level-1 distance picture. Twin: lib/scenes/field-slicer.ts.
precision highp float;
#include "../sdf/sdSphere.glsl"

uniform vec2 u_resolution;
uniform float u_sliceZ;
out vec4 fragColor;

const float RADIUS = 0.7;
const vec3 EYE = vec3(3.22, 2.1, 4.34); // far enough back that the plane stays in its panel at z = ±1
const float FOCAL = 2.7;
const float SLICE_HALF_SIZE = 1.2; // the slice shows x and y in [-1.2, 1.2]

// The 3D view marches the sphere with everything in front of the plane removed (max is Level 2's
// intersection), so the cut face lies in the plane and shows the slice where it is.
float map(vec3 p) {
    return max(sdSphere(p, RADIUS), p.z - u_sliceZ);
}

#include "../march/raymarch.glsl"
#include "../camera/pinholeRay.glsl"
#include "../color/distanceColor.glsl"

const vec3 BACKGROUND = vec3(0.055, 0.063, 0.082);
const vec3 PLANE_EDGE = vec3(0.98, 0.84, 0.35);

vec3 viewColor(vec2 uv, float pixel) {
    vec3 rd = pinholeRay(-EYE, uv, FOCAL);
    March m = raymarch(EYE, rd);
    vec3 color = BACKGROUND;
    float tSolid = m.status == MARCH_HIT ? m.t : FAR_LIMIT;
    if (m.status == MARCH_HIT) {
        vec3 p = EYE + m.t * rd;
        float footprint = pixel * m.t / FOCAL;
        if (p.z > u_sliceZ - footprint) {
            color = distanceColor(sdSphere(p, RADIUS), footprint); // the cut face: the slice in place
        } else {
            vec3 normal = p / RADIUS; // the sphere's own normal; Level 4 estimates one for any field
            color = vec3(0.62, 0.68, 0.8) * (0.2 + 0.75 * max(dot(normal, normalize(vec3(0.4, 0.8, 0.6))), 0.0));
        }
    }
    // The whole sphere as a faint ghost: its silhouette is where the ray passes RADIUS from the centre.
    float centreDistance = length(cross(rd, EYE));
    color += 0.35 * (1.0 - smoothstep(0.0, 2.0 * pixel, abs(centreDistance - RADIUS))) * (1.0 - color);
    // The slicing plane: translucent, painted with the field, its edge yellow.
    float tPlane = (u_sliceZ - EYE.z) / rd.z;
    vec3 q = EYE + tPlane * rd;
    float inset = SLICE_HALF_SIZE - max(abs(q.x), abs(q.y));
    if (tPlane > 0.0 && tPlane < tSolid - 1e-3 && inset > 0.0) {
        float footprint = pixel * tPlane / FOCAL;
        color = mix(color, distanceColor(sdSphere(q, RADIUS), footprint), 0.5);
        color = mix(color, PLANE_EDGE, 1.0 - smoothstep(footprint, 2.5 * footprint, inset));
    }
    return color;
}

vec3 sliceColor(vec2 uv, float pixel) {
    return distanceColor(sdSphere(vec3(uv * SLICE_HALF_SIZE, u_sliceZ), RADIUS), pixel * SLICE_HALF_SIZE);
}

void main() {
    // Wide canvases put the panels side by side, narrow ones stack them with the view on top.
    bool wide = u_resolution.x >= 1.5 * u_resolution.y;
    vec2 size = wide ? vec2(0.5 * u_resolution.x, u_resolution.y) : vec2(u_resolution.x, 0.5 * u_resolution.y);
    bool inView = wide ? gl_FragCoord.x < size.x : gl_FragCoord.y >= size.y;
    vec2 origin = inView ? vec2(0.0, wide ? 0.0 : size.y) : vec2(wide ? size.x : 0.0, 0.0);
    float shorter = min(size.x, size.y);
    vec2 uv = (2.0 * (gl_FragCoord.xy - origin) - size) / shorter;
    float pixel = 2.0 / shorter;
#ifdef RAW_OUTPUT
    // Test readback: the march (t, steps, status) in the view, the field value in the slice.
    if (inView) {
        March m = raymarch(EYE, pinholeRay(-EYE, uv, FOCAL));
        fragColor = vec4(m.t, float(m.steps), float(m.status), 0.0);
    } else {
        fragColor = vec4(sdSphere(vec3(uv * SLICE_HALF_SIZE, u_sliceZ), RADIUS), 0.0, 0.0, 1.0);
    }
#else
    vec3 color = inView ? viewColor(uv, pixel) : sliceColor(uv, pixel);
    // A one-pixel seam between the panels.
    vec2 fromSeam = wide ? vec2(gl_FragCoord.x - size.x, 1e9) : vec2(1e9, gl_FragCoord.y - size.y);
    if (min(abs(fromSeam.x), abs(fromSeam.y)) < 1.0) color = vec3(0.16, 0.18, 0.22);
    fragColor = vec4(color, 1.0);
#endif
}
