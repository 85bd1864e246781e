// shaders/sdf/sdMenger.glsl — Level 5: the Menger sponge, folded instead of carved.
/* bound, L = 1. use: float sdMenger(vec3 p, int iterations) — the sponge in the cube [−1, 1]³: each
   iteration folds space into one of the 20 kept sub-cubes and scales it by 3; the cube's distance, scaled back */
#include "sdBox.glsl"

float sdMenger(vec3 p, int iterations) {
    float scale = 1.0;
    for (int i = 0; i < iterations; i++) {
        // Mirror into the octant and sort x ≥ y ≥ z: one sub-cube stands for all 48 symmetric ones.
        p = abs(p);
        if (p.x < p.y) p.xy = p.yx;
        if (p.x < p.z) p.xz = p.zx;
        if (p.y < p.z) p.yz = p.zy;
        // Blow up the corner sub-cube to the whole cube; z in the upper third folds back to the
        // edge sub-cube, so the centre column (the hole) stays empty.
        p = 3.0 * p - vec3(2.0, 2.0, 0.0);
        if (p.z > 1.0) p.z -= 2.0;
        scale *= 3.0;
    }
    return sdBox(p, vec3(1.0)) / scale;
}
