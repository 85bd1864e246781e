// shaders/march/march.glsl — what raymarch() returns, shared by its 3D and 2D forms, and the tests
// every marcher shares: the direction guard, the hit test, the hit's depth and the relaxed marchers'
// back-step test.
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
// The smallest normal float32; GPUs flush anything smaller to 0.
const float FLOAT32_MIN_NORMAL = 1.17549435e-38;

// True for finite x; written as a comparison, which is false for NaN.
bool marchValueIsFinite(float x) {
    return abs(x) < 3.0e38;
}

// A direction the march can follow, from its squared length dot(rd, rd): a normal finite float32.
// A zero, non-finite or vanishing one (|rd| below about 1e-19, whose square flushes to 0) goes nowhere.
bool marchDirectionIsUsable(float lengthSquared) {
    return lengthSquared >= FLOAT32_MIN_NORMAL && marchValueIsFinite(lengthSquared);
}

// The hit test: the field below the relative band ε·t. At t = 0 the band is 0, so a camera inside
// a surface (d < 0) is a hit at t = 0.
bool marchReachedSurface(float d, float t) {
    return d <= max(SURFACE_EPSILON, FLOAT32_RESOLUTION) * t;
}

// Where a hit puts the surface: one sphere step past the last sample, t + d, at no evaluation.
// It never passes the first root t*. The march's values are divided by L, so along the unit
// direction g(s) = map(ro + s·rd) / L changes by at most |s − t|: with g(t) = d ≥ 0, g(s) ≥ d − (s − t)
// > 0 on [t, t + d), and the march has covered [0, t] with earlier spheres, so t* ≥ t + d. It is the
// most two samples can prove: g's slope is ≥ −1, so a secant step d / |slope| is ≥ d, and a thin
// feature can put the root at exactly t + d. A camera inside (d < 0 at t = 0) stays at t = 0.
float marchSurfaceDepth(float t, float d) {
    return t + max(d, 0.0);
}

// The relaxed marchers' back-step test: a step longer than dPrev leaves a gap between the spheres
// of its two ends unless the new value d is finite, not inside, and covers the rest of the step.
// A non-finite d is a gap too, so a step that lands where the field breaks down retreats first.
bool marchStepLeftGap(float step, float dPrev, float d) {
    return step > dPrev && (!marchValueIsFinite(d) || d < 0.0 || step > dPrev + d);
}
