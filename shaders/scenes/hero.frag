#version 300 es
// shaders/scenes/hero.frag — widgets/hero.ts (index.html): three shapes melting into one another
// above a glossy floor, all one distance function, lit with a soft shadow, ambient occlusion and a
// reflection that is simply a second march. It is Level 4's renderer with every stage on
// (shaders/render/heroShading.glsl). Twin: lib/scenes/hero.ts.
precision highp float;
#define STAGE_NORMALS
#define STAGE_LAMBERT
#define STAGE_HARD_SHADOW
#define STAGE_SOFT_SHADOW
#define STAGE_OCCLUSION
#define STAGE_MATERIALS
#define STAGE_REFLECTION
#define STAGE_SKY_FOG
#define STAGE_TONE_MAP
#include "../fields/heroField.glsl"
#include "../render/heroShading.glsl"
#include "../render/heroMain.glsl"
