mixture: *nowhere
flow: &self [*self]
