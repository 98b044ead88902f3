{#- Shared macros of the Rust templates. -#}
{% macro function(f) -%}
{% for line in f.doc %}/// {{ line }}
{% endfor -%}
#[inline]
#[must_use]
pub fn {{ f.name }}({% for p in f.params %}{{ p.name }}: {{ p.ty }}, {% endfor %}) -> {{ f.ret_ty }} {
{% for u in f.unused %}    let _ = {{ u }};
{% endfor -%}
{% for d in f.decls %}    {{ d }}
{% endfor -%}
{% for s in f.stmts %}    {{ s.lhs }} = {{ s.expr }};
{% endfor %}    {{ f.ret }}
}
{%- endmacro %}
