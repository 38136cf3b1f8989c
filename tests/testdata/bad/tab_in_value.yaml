# The tab character inside a quoted value.
scene: {id: "cart	pole"}
