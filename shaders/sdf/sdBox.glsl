// shaders/sdf/sdBox.glsl — Levels 4–5: the 3D box, Level 1's rectangle with a third component.
/* exact, L = 1. use: float sdBox(vec3 p, vec3 b) — distance to an axis-aligned box at the origin
   with half-extents b */
float sdBox(vec3 p, vec3 b) {
    vec3 q = abs(p) - b;
    return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0);
}
