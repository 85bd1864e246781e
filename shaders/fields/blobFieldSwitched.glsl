// shaders/fields/blobFieldSwitched.glsl — Level 3's scene as the "only a bound" box switches it,
// marched alike by the stepper and first light (at most one switch is on). Twin: firstLightField.
/* bound, L = 1 unless switched: FIELD_OVERESTIMATE claims more than the distance (L = 1.8),
   FIELD_TIMID far less (0.1). use: float blobFieldSwitched(vec3 p) */
#include "blobField.glsl"

float blobFieldSwitched(vec3 p) {
    float d = blobField(p);
#ifdef FIELD_OVERESTIMATE
    d *= 1.8; // leaps overshoot thin parts and edges
#endif
#ifdef FIELD_TIMID
    d *= 0.1; // a bound far below the truth: leaps crawl
#endif
    return d;
}
