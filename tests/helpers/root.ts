// The project's folder, for tests that read its files; scripts/test.mjs sets it.
export const ROOT = process.env.SIGNED_DISTANCE_ROOT ?? process.cwd();
