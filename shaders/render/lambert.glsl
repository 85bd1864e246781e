// shaders/render/lambert.glsl — Level 4, stage "Lambert": how much light a surface gets.
/* use: float lambert(vec3 n, vec3 l) — Lambert's cosine law for unit normal n and unit direction l
   toward the light: cos θ = n·l, and 0 for a surface that faces away */
float lambert(vec3 n, vec3 l) {
    return max(dot(n, l), 0.0);
}
