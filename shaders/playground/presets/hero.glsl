// The landing page's field: a sphere, a torus and a rounded box riding a
// breathing circle and melting into one another above a floor. Everything
// moves with u_time, the seconds since the start.
uniform float blend; // slider 0.05 0.8 0.38

const float TAU = 6.28318531;

// A turn by angle a, counter-clockwise: rotation(a) * v.
mat2 rotation(float a) {
    float c = cos(a);
    float s = sin(a);
    return mat2(c, s, -s, c);
}

vec3 shapeCentre(float i, float phase) {
    float orbit = 0.52 + 0.28 * sin(2.0 * phase);
    float angle = phase + i * TAU / 3.0;
    float height = 0.08 + 0.14 * sin(2.0 * phase + 2.1 * i);
    return vec3(orbit * cos(angle), height, orbit * sin(angle));
}

float map(vec3 p) {
    float phase = TAU * u_time / 24.0;
    float sphere = sdSphere(p - shapeCentre(0.0, phase), 0.42);
    vec3 t = p - shapeCentre(1.0, phase);
    t.xz = rotation(2.0 * phase) * t.xz;
    t.yz = rotation(1.1) * t.yz;
    float torus = sdTorus(t, 0.36, 0.12);
    vec3 b = p - shapeCentre(2.0, phase);
    b.xz = rotation(-3.0 * phase) * b.xz;
    b.xy = rotation(0.6) * b.xy;
    float box = sdBox(b, vec3(0.27)) - 0.04;
    float shapes = opSmoothUnion(sphere, torus, blend);
    shapes = opSmoothUnion(shapes, box, blend);
    return opUnion(shapes, sdPlane(p, vec3(0.0, 1.0, 0.0), 0.72));
}
