// One pillar with a ball on top, and space folded into cells so that it
// stands everywhere. The copies stay exact while each fits inside its cell:
// below a spacing of 0.7 they start to clip.
uniform float spacing; // slider 0.7 4.0 2.0

float map(vec3 p) {
    vec3 q = p;
    q.xz = opRepeat(q.xz, vec2(spacing));
    float pillar = sdBox(q, vec3(0.2, 1.0, 0.2));
    float ball = sdSphere(q - vec3(0.0, 1.25, 0.0), 0.35);
    float ground = sdPlane(p, vec3(0.0, 1.0, 0.0), 1.0);
    return opUnion(opSmoothUnion(pillar, ball, 0.15), ground);
}
