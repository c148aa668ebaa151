"""The pitcher game (the paper's section 9): the strike board judge (:mod:`.board`), the aim
solver (:mod:`.aim`), difficulties (:mod:`.difficulty`), one pitch of the game on the MuJoCo
path (:mod:`.pitching`) and a round's rules and score (:mod:`.rules`). The browser front end
and its server are :mod:`ballthrow.web`."""
