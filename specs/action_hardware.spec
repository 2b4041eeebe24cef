// action_hardware.spec -- the action planner with the hardware's 18-degree heading changes
// (Sec. IX-A: "hardware 6x6 grid of 1 m cells, 18 deg turns in 5 steps").
//
// Without a map the action games use the paper's 2.7 m coarse cells (26 x 26 fine cells).
// The hardware's 1 m cells cannot hold a 5-step 90-degree turn of 0.21 m steps between
// b_safety bands (the turn alone is about 0.8 m wide), so this spec keeps the coarse cell of
// the simulation and changes only the heading granularity: 20 headings of 18 degrees.
// A U-turn (10 steps of 18 degrees) leaves no common entry state here. KNOWN FAILURE: since the
// action games follow the lateral kernel's keyframe library (specc.rom.kernel), even the
// straight/left/right games share no entry state on this robot, and `specc compile` stops with
// L0106 (it compiled to three games under the earlier keyframe rules, which did not keep the
// phase-space planner executable); `specc check` passes.
spec action_hardware;

robot {
  h_apex 0.985;
  v_apex 0.2..0.7;
  v_max 1.0;
  dy2 0.14;
  step_lengths [0.21, 0.28, 0.31, 0.38, 0.42, 0.43, 0.47, 0.52];
  heading_changes [-18, 0, 18];
  step_heights [-0.2, -0.1, 0, 0.1, 0.2];
  b_safety 0.52;
  fine_cells 26;
}
