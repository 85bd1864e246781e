// A sphere, and nothing else yet. Drag the slider, then add a shape from
// the palette and combine the two distances.
uniform float radius; // slider 0.2 1.5 1.0

float map(vec3 p) {
    return sdSphere(p, radius);
}
