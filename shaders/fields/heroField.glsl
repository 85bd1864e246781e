// shaders/fields/heroField.glsl — the landing hero's scene: three shapes melting into one another
// above a floor, one distance function, its camera and the moment's placement. Shared by
// shaders/scenes/hero.frag and the renderer Level 4 assembles (scenes/renderer.frag). Twin: lib/scenes/hero.ts.
/* use: float map(vec3 p) — the scene; call placeShapes(time) once per pixel first; shapes(p) is the
   blend without the floor, onFloor(p) tells which part a point is nearer; albedo(p) and mirrorAt(…)
   are its surfaces for the renderer's stages (heroMaterials.glsl, heroMirror.glsl) */
#include "../sdf/sdSphere.glsl"
#include "../sdf/sdTorus.glsl"
#include "../sdf/sdBox.glsl"
#include "../sdf/sdPlane.glsl"
#include "../ops/opSmoothUnion.glsl"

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
// bound (it never overestimates) and the three shapes need not be asked. Nearer than BOUND_SWITCH
// the blend is held between the sphere's distance and 2·BOUND_SWITCH − that distance, which meet
// at the switch: the field has no step there and still grows no faster than distance, and it is
// the blend itself wherever the blend is below BOUND_SWITCH, as for the occlusion's taps (at most
// 0.52 high), which read a step in the field as a ring on the open floor.
const vec3 GROUP_CENTRE = vec3(0.0, 0.08, 0.0);
const float GROUP_RADIUS = 1.6;
const float BOUND_SWITCH = 0.6;

float shapes(vec3 p) {
    float bound = length(p - GROUP_CENTRE) - GROUP_RADIUS;
    if (bound > BOUND_SWITCH) return bound;
    vec3 d = shapeDistances(p);
    float blend = opSmoothUnion(opSmoothUnion(d.x, d.y, BLEND), d.z, BLEND);
    return max(bound, min(blend, 2.0 * BOUND_SWITCH - bound));
}

#include "../render/costCount.glsl"

float map(vec3 p) {
    COUNT_EVALUATION();
    return min(shapes(p), sdPlane(p, vec3(0.0, 1.0, 0.0), FLOOR_HEIGHT));
}

// Which surface a hit belongs to: the nearer of the two parts of map().
bool onFloor(vec3 p) {
    return sdPlane(p, vec3(0.0, 1.0, 0.0), FLOOR_HEIGHT) < shapes(p);
}

#ifdef STAGE_MATERIALS
#include "heroMaterials.glsl"
#endif
#ifdef STAGE_REFLECTION
#include "heroMirror.glsl"
#endif
