"""The ``dialnav`` command line. Each module here contributes commands through :data:`COMMANDS`."""
