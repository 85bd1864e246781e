// shaders/camera/lookAt.glsl — Level 4: a camera pointed at a target.
/* use: mat3 lookAt(vec3 eye, vec3 target, vec3 up) — the camera's basis as columns (right, up, forward):
   forward from eye to target, right perpendicular to it and to the world's up, up completing the frame;
   a ray through screen point uv at focal length f is normalize(lookAt(…) * vec3(uv, f)) */
mat3 lookAt(vec3 eye, vec3 target, vec3 up) {
    vec3 forward = normalize(target - eye);
    vec3 right = normalize(cross(forward, up));
    return mat3(right, cross(right, forward), forward);
}
