"""The penalty shoot-out: its API (routes), high scores and the arena the page draws."""
