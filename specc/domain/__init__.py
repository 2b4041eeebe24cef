"""Domain lowering: maps, dynamic obstacles, visibility and belief to the navigation game."""
