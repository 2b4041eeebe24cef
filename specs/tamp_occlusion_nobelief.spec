// tamp_occlusion_nobelief.spec -- the no-belief baseline of tamp_occlusion.spec (Fig. 16(b)):
// the same map, obstacle, sensor and robot with `belief none`: out of sight, the obstacle may
// be in any non-visible cell. Run both with the same obstacle script and compare
// (python -m runtime.tamp.fig16).
spec tamp_occlusion_nobelief;

map occlusion {
  cell_size 2.7;
  legend {
    'S' start;
    'A' goal A;
    'B' goal B;
  }
  grid {
    "A......"
    "......."
    "S..##.."
    "...##.."
    "......."
    "......B"
  }
}

regions {
  legend {
    'n' north; 's' south; 'w' west; 'a' west_near; 'b' east_near; 'e' east;
  }
  grid {
    "nnnnnnn"
    "nnnnnnn"
    "wwa##be"
    "wwa##be"
    "sssssss"
    "sssssss"
  }
}

obstacle bob {
  start (5, 3);
  speed 1;
  moves 8;
}

sensor {
  range 2;
  metric chebyshev;
  occlusion on;
}

task {
  visit A, B;
  belief none;
}

robot {
  h_apex 0.985;
  v_apex 0.2..0.7;
  v_max 1.0;
  dy1 0.10;
  dy2 0.14;
  step_lengths [0.21, 0.42];
  heading_changes [-22.5, 0, 22.5];
  step_heights [-0.2, -0.1, 0, 0.1, 0.2];
  b_safety 0.52;
  fine_cells 26;
}
