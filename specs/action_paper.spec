// action_paper.spec -- the action planner of the paper (Sec. VI-B, VI-C, Table III).
// Three games (straight, left, right), 26 x 26 fine cells per 2.7 m cell; the entry contract
// that lets them follow each other keeps 296 entry states. With the turning sequences of the
// lateral kernel's keyframe library the U-turn game wins from no entry state, so it is left out
// (a navigation game using this robot never asks for a reversal inside a cell: L0108).
spec action_paper;

robot {
  h_apex 0.985;
  v_apex 0.2..0.7;
  v_max 1.0;
  dy1 0.10;
  dy2 0.14;
  step_lengths [0.21, 0.28, 0.31, 0.38, 0.42, 0.43, 0.47, 0.52];
  heading_changes [-22.5, 0, 22.5];
  step_heights [-0.2, -0.1, 0, 0.1, 0.2];
  b_safety 0.52;
  fine_cells 26;
}
