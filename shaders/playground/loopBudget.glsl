// shaders/playground/loopBudget.glsl — Level 5's playground: the budget the loops of the reader's code
// spend from, one pass at a time, so that none runs for ever on any GPU (lib/playground/loops.ts).
/* use: bool loopGoesOn(int line, int passes) — whether the loop on this line of the reader's code, which
   has made `passes` passes since it started, may make one more: not past LOOP_PASSES, nor once this pixel's
   LOOP_BUDGET passes in all are spent; a loop cut short spends the rest, so no loop runs again in the pixel.
   int loopCutLine — the line of the first loop cut short in this pixel, 0 while none was */
#ifndef LOOP_PASSES
#define LOOP_PASSES 1024
#endif
#ifndef LOOP_BUDGET
#define LOOP_BUDGET 16384
#endif
int loopBudgetLeft = LOOP_BUDGET;
int loopCutLine = 0;

bool loopGoesOn(int line, int passes) {
    if (passes < LOOP_PASSES && loopBudgetLeft > 0) {
        loopBudgetLeft--;
        return true;
    }
    loopBudgetLeft = 0;
    if (loopCutLine == 0) loopCutLine = line;
    return false;
}
