// shaders/sdf/sdMandelbulb.glsl — Level 5: a fractal whose field is an estimate, not a distance.
/* not a bound, L = 4 outside the set at power 8 and 8 iterations (sampled; inside it has none). use: float sdMandelbulb(vec3 p, float power, int iterations) — the
   Mandelbulb: z ↦ z^power + p in spherical coordinates, and 0.5·log(r)·r/dr from the running derivative dr */
const float MANDELBULB_BAILOUT = 2.0;

float sdMandelbulb(vec3 p, float power, int iterations) {
    vec3 z = p;
    float dr = 1.0;
    // Kept above zero so acos(z.z / r) and pow(r, power − 1) stay defined at the origin.
    float r = max(length(z), 1e-20);
    for (int i = 0; i < iterations && r <= MANDELBULB_BAILOUT; i++) {
        dr = power * pow(r, power - 1.0) * dr + 1.0;
        float theta = power * acos(clamp(z.z / r, -1.0, 1.0));
        float phi = power * atan(z.y, z.x);
        z = pow(r, power) * vec3(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta)) + p;
        r = max(length(z), 1e-20);
    }
    return 0.5 * log(r) * r / dr;
}
