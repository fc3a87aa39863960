"""Drawing: pictures of maps and hallway graphs (Pillow), kept out of the algorithms."""

from dialnav.viz.maps import render_map, save_png

__all__ = ["render_map", "save_png"]
