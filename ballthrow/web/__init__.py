"""The browser front end: a Starlette app served by uvicorn (``ballthrow play``).

The server is assembled from registered modules, with no special cases:

- **pages** (:data:`registry.PAGES`): a :class:`registry.Page` serves one HTML file from
  ``static/`` at its path (``/`` is the pitcher game); its scripts and styles are under
  ``/static/``.
- **API route groups** (:data:`registry.APIS`): an :class:`registry.ApiGroup` returns its
  Starlette routes given the app's :class:`context.Context` (the physics pool, the high-score
  database, a per-group state dictionary).

To add a page or a group (say, a workbench at ``/workbench`` with its own API), write a module
that calls ``PAGES.add("workbench", Page(...))`` and/or ``APIS.add("workbench", ApiGroup(...))``,
and list it in the registry's ``modules`` in :mod:`.registry`. Physics never runs on the
event loop: handlers ``await ctx.physics.run(fn, *args)`` on the process pool. See
docs/web.md for the API contract."""
