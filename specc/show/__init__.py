"""Pictures of specs with matplotlib: the map and its overlays (``mapfig``), plays as frames
(``playfig``), written deterministically as PNG and SVG (``save``)."""
