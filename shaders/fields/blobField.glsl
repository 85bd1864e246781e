// shaders/fields/blobField.glsl — Level 3's scene, shared by the stepper and first light.
/* bound, L = 1. use: float blobField(vec3 p) — three spheres whose centres lie in the plane
   y = 0.2, smoothly united; cut by that plane it is the smooth union of three circles */
#include "../sdf/sdSphere.glsl"
#include "../ops/opSmoothUnion.glsl"

float blobField(vec3 p) {
    float big = sdSphere(p - vec3(0.2, 0.2, 0.15), 0.55);
    float back = sdSphere(p - vec3(0.8, 0.2, -0.6), 0.38);
    float small = sdSphere(p - vec3(-0.3, 0.2, -0.62), 0.24);
    return opSmoothUnion(opSmoothUnion(big, back, 0.35), small, 0.35);
}
