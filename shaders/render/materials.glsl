// shaders/render/materials.glsl — Level 4, stage "materials": surfaces wear the scene's colours
// (its albedo(p)) and throw back a highlight of the sun.
/* use: float highlight(vec3 n, vec3 rd, vec3 l) — how much of a light along unit l a surface of unit
   normal n, seen along rd, throws back toward the eye */
float highlight(vec3 n, vec3 rd, vec3 l) {
    return pow(max(dot(reflect(rd, n), l), 0.0), 40.0);
}
