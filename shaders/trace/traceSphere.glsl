// shaders/trace/traceSphere.glsl — Level 5: a sphere found by algebra, not by marching.
/* use: float traceSphere(vec3 ro, vec3 rd, vec3 centre, float radius, float tmin) — the first root t ≥ tmin of
   |ro + t·rd − centre|² = radius² for a unit rd (a quadratic in t), or −1 where the ray passes the sphere */
float traceSphere(vec3 ro, vec3 rd, vec3 centre, float radius, float tmin) {
    vec3 oc = ro - centre;
    float b = dot(oc, rd);
    float c = dot(oc, oc) - radius * radius;
    float discriminant = b * b - c;
    if (discriminant < 0.0) return -1.0;
    float h = sqrt(discriminant);
    // The nearer root first; from inside the sphere the nearer one lies behind the ray.
    if (-b - h >= tmin) return -b - h;
    if (-b + h >= tmin) return -b + h;
    return -1.0;
}
