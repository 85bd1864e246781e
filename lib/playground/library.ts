// The library files the playground links a reader's program against, as text: the sdf/ and ops/
// files its palette offers and the march, light, camera and render files of its renderer (Level 4's).
// The linker reads them through readLibrary, exactly as the build reads shaders/ from disk.
import type { ReadShader } from '../glsl/link.ts';
import sdBoxSource from '../../shaders/sdf/sdBox.glsl' with { type: 'text' };
import sdBox2Source from '../../shaders/sdf/sdBox2.glsl' with { type: 'text' };
import sdCircleSource from '../../shaders/sdf/sdCircle.glsl' with { type: 'text' };
import sdEllipseSource from '../../shaders/sdf/sdEllipse.glsl' with { type: 'text' };
import sdEllipsoidSource from '../../shaders/sdf/sdEllipsoid.glsl' with { type: 'text' };
import sdMandelbulbSource from '../../shaders/sdf/sdMandelbulb.glsl' with { type: 'text' };
import sdMengerSource from '../../shaders/sdf/sdMenger.glsl' with { type: 'text' };
import sdEquilateralTriangleSource from '../../shaders/sdf/sdEquilateralTriangle.glsl' with { type: 'text' };
import sdPlaneSource from '../../shaders/sdf/sdPlane.glsl' with { type: 'text' };
import sdSegmentSource from '../../shaders/sdf/sdSegment.glsl' with { type: 'text' };
import sdSphereSource from '../../shaders/sdf/sdSphere.glsl' with { type: 'text' };
import sdTorusSource from '../../shaders/sdf/sdTorus.glsl' with { type: 'text' };
import opIntersectionSource from '../../shaders/ops/opIntersection.glsl' with { type: 'text' };
import opMirrorSource from '../../shaders/ops/opMirror.glsl' with { type: 'text' };
import opRepeatSource from '../../shaders/ops/opRepeat.glsl' with { type: 'text' };
import opSmoothUnionSource from '../../shaders/ops/opSmoothUnion.glsl' with { type: 'text' };
import opSubtractionSource from '../../shaders/ops/opSubtraction.glsl' with { type: 'text' };
import opUnionSource from '../../shaders/ops/opUnion.glsl' with { type: 'text' };
import opWaveSource from '../../shaders/ops/opWave.glsl' with { type: 'text' };
import marchSource from '../../shaders/march/march.glsl' with { type: 'text' };
import raymarchSource from '../../shaders/march/raymarch.glsl' with { type: 'text' };
import ambientOcclusionSource from '../../shaders/light/ambientOcclusion.glsl' with { type: 'text' };
import calcNormalSource from '../../shaders/light/calcNormal.glsl' with { type: 'text' };
import calcNormalCentralSource from '../../shaders/light/calcNormalCentral.glsl' with { type: 'text' };
import calcNormalForwardSource from '../../shaders/light/calcNormalForward.glsl' with { type: 'text' };
import calcNormalTetrahedralSource from '../../shaders/light/calcNormalTetrahedral.glsl' with { type: 'text' };
import softShadowSource from '../../shaders/light/softShadow.glsl' with { type: 'text' };
import lookAtSource from '../../shaders/camera/lookAt.glsl' with { type: 'text' };
import softShadowImprovedSource from '../../shaders/light/softShadowImproved.glsl' with { type: 'text' };
import pinholeRaySource from '../../shaders/camera/pinholeRay.glsl' with { type: 'text' };
import playgroundRenderSource from '../../shaders/playground/render.glsl' with { type: 'text' };
import playgroundFieldCheckSource from '../../shaders/playground/fieldCheck.glsl' with { type: 'text' };
import playgroundLoopBudgetSource from '../../shaders/playground/loopBudget.glsl' with { type: 'text' };
import playgroundMouseOrbitSource from '../../shaders/playground/mouseOrbit.glsl' with { type: 'text' };
import costCountSource from '../../shaders/render/costCount.glsl' with { type: 'text' };
import heroShadingSource from '../../shaders/render/heroShading.glsl' with { type: 'text' };
import lambertSource from '../../shaders/render/lambert.glsl' with { type: 'text' };
import materialsSource from '../../shaders/render/materials.glsl' with { type: 'text' };
import hardShadowSource from '../../shaders/render/hardShadow.glsl' with { type: 'text' };
import reflectionSource from '../../shaders/render/reflection.glsl' with { type: 'text' };
import skyFogSource from '../../shaders/render/skyFog.glsl' with { type: 'text' };
import gammaSource from '../../shaders/render/gamma.glsl' with { type: 'text' };
import toneMapSource from '../../shaders/render/toneMap.glsl' with { type: 'text' };
import viridisSource from '../../shaders/color/viridis.glsl' with { type: 'text' };

/** Every file the playground can link, by its path under shaders/. */
export const LIBRARY_SOURCES: Readonly<Record<string, string>> = {
    'sdf/sdBox.glsl': sdBoxSource,
    'sdf/sdBox2.glsl': sdBox2Source,
    'sdf/sdCircle.glsl': sdCircleSource,
    'sdf/sdEllipse.glsl': sdEllipseSource,
    'sdf/sdEllipsoid.glsl': sdEllipsoidSource,
    'sdf/sdMandelbulb.glsl': sdMandelbulbSource,
    'sdf/sdMenger.glsl': sdMengerSource,
    'sdf/sdEquilateralTriangle.glsl': sdEquilateralTriangleSource,
    'sdf/sdPlane.glsl': sdPlaneSource,
    'sdf/sdSegment.glsl': sdSegmentSource,
    'sdf/sdSphere.glsl': sdSphereSource,
    'sdf/sdTorus.glsl': sdTorusSource,
    'ops/opIntersection.glsl': opIntersectionSource,
    'ops/opMirror.glsl': opMirrorSource,
    'ops/opRepeat.glsl': opRepeatSource,
    'ops/opSmoothUnion.glsl': opSmoothUnionSource,
    'ops/opSubtraction.glsl': opSubtractionSource,
    'ops/opUnion.glsl': opUnionSource,
    'ops/opWave.glsl': opWaveSource,
    'march/march.glsl': marchSource,
    'march/raymarch.glsl': raymarchSource,
    'light/ambientOcclusion.glsl': ambientOcclusionSource,
    'light/calcNormal.glsl': calcNormalSource,
    'light/calcNormalCentral.glsl': calcNormalCentralSource,
    'light/calcNormalForward.glsl': calcNormalForwardSource,
    'light/calcNormalTetrahedral.glsl': calcNormalTetrahedralSource,
    'light/softShadow.glsl': softShadowSource,
    'camera/lookAt.glsl': lookAtSource,
    'light/softShadowImproved.glsl': softShadowImprovedSource,
    'camera/pinholeRay.glsl': pinholeRaySource,
    'playground/render.glsl': playgroundRenderSource,
    'playground/fieldCheck.glsl': playgroundFieldCheckSource,
    'playground/loopBudget.glsl': playgroundLoopBudgetSource,
    'playground/mouseOrbit.glsl': playgroundMouseOrbitSource,
    'color/viridis.glsl': viridisSource,
    'render/costCount.glsl': costCountSource,
    'render/heroShading.glsl': heroShadingSource,
    'render/lambert.glsl': lambertSource,
    'render/materials.glsl': materialsSource,
    'render/hardShadow.glsl': hardShadowSource,
    'render/reflection.glsl': reflectionSource,
    'render/skyFog.glsl': skyFogSource,
    'render/gamma.glsl': gammaSource,
    'render/toneMap.glsl': toneMapSource,
};

export const readLibrary: ReadShader = (path) => (Object.hasOwn(LIBRARY_SOURCES, path) ? LIBRARY_SOURCES[path] : undefined);
