// shaders/march/march.glsl — what raymarch() returns, shared by its 3D and 2D forms.
/* use: struct March { float t; int steps; int status; } with status MARCH_HIT, MARCH_MISS or
   MARCH_OUT_OF_STEPS; steps counts evaluations of map(), whose values are divided by MAP_LIPSCHITZ */
struct March {
    float t;
    int steps;
    int status;
};

const int MARCH_HIT = 1;
const int MARCH_MISS = 2;
const int MARCH_OUT_OF_STEPS = 3;

// The scene field's Lipschitz constant, a property of the field and not a knob: a scene whose
// field can grow faster than distance #defines it above its includes, and every step is f / L.
#ifndef MAP_LIPSCHITZ
#define MAP_LIPSCHITZ 1.0
#endif

// float32 carries 24 significant bits: a threshold below t · 2^-23 cannot be resolved at t.
const float FLOAT32_RESOLUTION = 1.1920929e-7;

// True for finite x; written as a comparison, which is false for NaN.
bool marchValueIsFinite(float x) {
    return abs(x) < 3.0e38;
}
