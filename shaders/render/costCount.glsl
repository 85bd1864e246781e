// shaders/render/costCount.glsl — the renderer's tally of map() evaluations, by the stage that asked:
// the cost view paints it and the cost readback writes it. A scene's map() calls COUNT_EVALUATION().
/* use: COST_STAGE(n) before a stage's calls (0 marches, 1 normals, 2 shadow march, 3 occlusion taps);
   vec4 evaluations — the tally, with COST_VIEW or COST_OUTPUT defined; otherwise both macros are empty;
   vec3 costViewColor() — the cost view's colour of the tally (COST_VIEW) */
#ifdef COST_VIEW
#define COUNT_EVALUATIONS
#else
#ifdef COST_OUTPUT
#define COUNT_EVALUATIONS
#endif
#endif
#ifdef COUNT_EVALUATIONS
vec4 evaluations = vec4(0.0);
int costStage = 0;
#define COST_STAGE(stage) costStage = stage
#define COUNT_EVALUATION() evaluations[costStage] += 1.0
#else
#define COST_STAGE(stage)
#define COUNT_EVALUATION()
#endif

#ifdef COST_VIEW
#include "../color/viridis.glsl"

// Every evaluation this pixel asked of map(), on the step-cost colour map.
vec3 costViewColor() {
    return viridis(dot(evaluations, vec4(1.0)) / float(MAX_STEPS));
}
#endif
