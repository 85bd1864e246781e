// The look-at camera's outside view frames the camera and its frustum at every orbit and focal length.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { LOOK } from '../../lib/scenes/look-at-camera.ts';
import { type Projected, frustum, projectInto } from '../../lib/scenes/outside-view.ts';

// The outside view's canvas beside the picture: 4 : 3 on a desktop, a little wider on a phone.
for (const aspect of [4 / 3, 1.6]) {
    test(`the camera and its frustum stay inside an outside view of aspect ${aspect.toFixed(2)} at every orbit and focal length`, () => {
        const at: Projected = { x: 0, y: 0, depth: 0 };
        const outside: string[] = [];
        for (let azimuth = LOOK.azimuthRange[0]; azimuth <= LOOK.azimuthRange[1]; azimuth += 15) {
            for (const elevation of [LOOK.elevationRange[0], 20, 45, LOOK.elevationRange[1]]) {
                for (const focal of [LOOK.focalRange[0], 1.8, LOOK.focalRange[1]]) {
                    const { eye, corners } = frustum({ azimuth, elevation, focal }, 2);
                    for (const point of [eye, ...corners]) {
                        // A margin of a fortieth of the view's height all round, for the camera's dot and the lines' width.
                        const seen = projectInto(point[0], point[1], point[2], at) && Math.abs(at.x) <= aspect - 0.05 && Math.abs(at.y) <= 0.95;
                        if (!seen) outside.push(`azimuth ${azimuth}, elevation ${elevation}, f ${focal}: (${at.x.toFixed(2)}, ${at.y.toFixed(2)})`);
                    }
                }
            }
        }
        assert.deepEqual(outside, []);
    });
}
