"""Pitch design: a pitcher's arsenal from Statcast (:mod:`.arsenal`, :mod:`.measure`), tunnels,
side-by-side comparisons and the movement chart."""
