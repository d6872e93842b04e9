<?xml version="1.0"?>
<robot name="chain">
<link name="l0"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<link name="l1"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1" type="fixed"><parent link="l0"/><child link="l1"/></joint>
<link name="l2"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j2" type="fixed"><parent link="l1"/><child link="l2"/></joint>
<link name="l3"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j3" type="fixed"><parent link="l2"/><child link="l3"/></joint>
<link name="l4"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j4" type="fixed"><parent link="l3"/><child link="l4"/></joint>
<link name="l5"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j5" type="fixed"><parent link="l4"/><child link="l5"/></joint>
<link name="l6"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j6" type="fixed"><parent link="l5"/><child link="l6"/></joint>
<link name="l7"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j7" type="fixed"><parent link="l6"/><child link="l7"/></joint>
<link name="l8"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j8" type="fixed"><parent link="l7"/><child link="l8"/></joint>
<link name="l9"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j9" type="fixed"><parent link="l8"/><child link="l9"/></joint>
<link name="l10"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j10" type="fixed"><parent link="l9"/><child link="l10"/></joint>
<link name="l11"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j11" type="fixed"><parent link="l10"/><child link="l11"/></joint>
<link name="l12"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j12" type="fixed"><parent link="l11"/><child link="l12"/></joint>
<link name="l13"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j13" type="fixed"><parent link="l12"/><child link="l13"/></joint>
<link name="l14"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j14" type="fixed"><parent link="l13"/><child link="l14"/></joint>
<link name="l15"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j15" type="fixed"><parent link="l14"/><child link="l15"/></joint>
<link name="l16"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j16" type="fixed"><parent link="l15"/><child link="l16"/></joint>
<link name="l17"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j17" type="fixed"><parent link="l16"/><child link="l17"/></joint>
<link name="l18"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j18" type="fixed"><parent link="l17"/><child link="l18"/></joint>
<link name="l19"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j19" type="fixed"><parent link="l18"/><child link="l19"/></joint>
<link name="l20"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j20" type="fixed"><parent link="l19"/><child link="l20"/></joint>
<link name="l21"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j21" type="fixed"><parent link="l20"/><child link="l21"/></joint>
<link name="l22"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j22" type="fixed"><parent link="l21"/><child link="l22"/></joint>
<link name="l23"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j23" type="fixed"><parent link="l22"/><child link="l23"/></joint>
<link name="l24"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j24" type="fixed"><parent link="l23"/><child link="l24"/></joint>
<link name="l25"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j25" type="fixed"><parent link="l24"/><child link="l25"/></joint>
<link name="l26"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j26" type="fixed"><parent link="l25"/><child link="l26"/></joint>
<link name="l27"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j27" type="fixed"><parent link="l26"/><child link="l27"/></joint>
<link name="l28"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j28" type="fixed"><parent link="l27"/><child link="l28"/></joint>
<link name="l29"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j29" type="fixed"><parent link="l28"/><child link="l29"/></joint>
<link name="l30"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j30" type="fixed"><parent link="l29"/><child link="l30"/></joint>
<link name="l31"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j31" type="fixed"><parent link="l30"/><child link="l31"/></joint>
<link name="l32"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j32" type="fixed"><parent link="l31"/><child link="l32"/></joint>
<link name="l33"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j33" type="fixed"><parent link="l32"/><child link="l33"/></joint>
<link name="l34"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j34" type="fixed"><parent link="l33"/><child link="l34"/></joint>
<link name="l35"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j35" type="fixed"><parent link="l34"/><child link="l35"/></joint>
<link name="l36"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j36" type="fixed"><parent link="l35"/><child link="l36"/></joint>
<link name="l37"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j37" type="fixed"><parent link="l36"/><child link="l37"/></joint>
<link name="l38"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j38" type="fixed"><parent link="l37"/><child link="l38"/></joint>
<link name="l39"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j39" type="fixed"><parent link="l38"/><child link="l39"/></joint>
<link name="l40"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j40" type="fixed"><parent link="l39"/><child link="l40"/></joint>
<link name="l41"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j41" type="fixed"><parent link="l40"/><child link="l41"/></joint>
<link name="l42"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j42" type="fixed"><parent link="l41"/><child link="l42"/></joint>
<link name="l43"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j43" type="fixed"><parent link="l42"/><child link="l43"/></joint>
<link name="l44"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j44" type="fixed"><parent link="l43"/><child link="l44"/></joint>
<link name="l45"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j45" type="fixed"><parent link="l44"/><child link="l45"/></joint>
<link name="l46"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j46" type="fixed"><parent link="l45"/><child link="l46"/></joint>
<link name="l47"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j47" type="fixed"><parent link="l46"/><child link="l47"/></joint>
<link name="l48"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j48" type="fixed"><parent link="l47"/><child link="l48"/></joint>
<link name="l49"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j49" type="fixed"><parent link="l48"/><child link="l49"/></joint>
<link name="l50"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j50" type="fixed"><parent link="l49"/><child link="l50"/></joint>
<link name="l51"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j51" type="fixed"><parent link="l50"/><child link="l51"/></joint>
<link name="l52"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j52" type="fixed"><parent link="l51"/><child link="l52"/></joint>
<link name="l53"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j53" type="fixed"><parent link="l52"/><child link="l53"/></joint>
<link name="l54"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j54" type="fixed"><parent link="l53"/><child link="l54"/></joint>
<link name="l55"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j55" type="fixed"><parent link="l54"/><child link="l55"/></joint>
<link name="l56"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j56" type="fixed"><parent link="l55"/><child link="l56"/></joint>
<link name="l57"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j57" type="fixed"><parent link="l56"/><child link="l57"/></joint>
<link name="l58"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j58" type="fixed"><parent link="l57"/><child link="l58"/></joint>
<link name="l59"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j59" type="fixed"><parent link="l58"/><child link="l59"/></joint>
<link name="l60"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j60" type="fixed"><parent link="l59"/><child link="l60"/></joint>
<link name="l61"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j61" type="fixed"><parent link="l60"/><child link="l61"/></joint>
<link name="l62"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j62" type="fixed"><parent link="l61"/><child link="l62"/></joint>
<link name="l63"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j63" type="fixed"><parent link="l62"/><child link="l63"/></joint>
<link name="l64"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j64" type="fixed"><parent link="l63"/><child link="l64"/></joint>
<link name="l65"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j65" type="fixed"><parent link="l64"/><child link="l65"/></joint>
<link name="l66"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j66" type="fixed"><parent link="l65"/><child link="l66"/></joint>
<link name="l67"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j67" type="fixed"><parent link="l66"/><child link="l67"/></joint>
<link name="l68"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j68" type="fixed"><parent link="l67"/><child link="l68"/></joint>
<link name="l69"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j69" type="fixed"><parent link="l68"/><child link="l69"/></joint>
<link name="l70"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j70" type="fixed"><parent link="l69"/><child link="l70"/></joint>
<link name="l71"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j71" type="fixed"><parent link="l70"/><child link="l71"/></joint>
<link name="l72"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j72" type="fixed"><parent link="l71"/><child link="l72"/></joint>
<link name="l73"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j73" type="fixed"><parent link="l72"/><child link="l73"/></joint>
<link name="l74"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j74" type="fixed"><parent link="l73"/><child link="l74"/></joint>
<link name="l75"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j75" type="fixed"><parent link="l74"/><child link="l75"/></joint>
<link name="l76"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j76" type="fixed"><parent link="l75"/><child link="l76"/></joint>
<link name="l77"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j77" type="fixed"><parent link="l76"/><child link="l77"/></joint>
<link name="l78"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j78" type="fixed"><parent link="l77"/><child link="l78"/></joint>
<link name="l79"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j79" type="fixed"><parent link="l78"/><child link="l79"/></joint>
<link name="l80"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j80" type="fixed"><parent link="l79"/><child link="l80"/></joint>
<link name="l81"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j81" type="fixed"><parent link="l80"/><child link="l81"/></joint>
<link name="l82"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j82" type="fixed"><parent link="l81"/><child link="l82"/></joint>
<link name="l83"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j83" type="fixed"><parent link="l82"/><child link="l83"/></joint>
<link name="l84"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j84" type="fixed"><parent link="l83"/><child link="l84"/></joint>
<link name="l85"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j85" type="fixed"><parent link="l84"/><child link="l85"/></joint>
<link name="l86"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j86" type="fixed"><parent link="l85"/><child link="l86"/></joint>
<link name="l87"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j87" type="fixed"><parent link="l86"/><child link="l87"/></joint>
<link name="l88"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j88" type="fixed"><parent link="l87"/><child link="l88"/></joint>
<link name="l89"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j89" type="fixed"><parent link="l88"/><child link="l89"/></joint>
<link name="l90"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j90" type="fixed"><parent link="l89"/><child link="l90"/></joint>
<link name="l91"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j91" type="fixed"><parent link="l90"/><child link="l91"/></joint>
<link name="l92"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j92" type="fixed"><parent link="l91"/><child link="l92"/></joint>
<link name="l93"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j93" type="fixed"><parent link="l92"/><child link="l93"/></joint>
<link name="l94"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j94" type="fixed"><parent link="l93"/><child link="l94"/></joint>
<link name="l95"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j95" type="fixed"><parent link="l94"/><child link="l95"/></joint>
<link name="l96"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j96" type="fixed"><parent link="l95"/><child link="l96"/></joint>
<link name="l97"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j97" type="fixed"><parent link="l96"/><child link="l97"/></joint>
<link name="l98"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j98" type="fixed"><parent link="l97"/><child link="l98"/></joint>
<link name="l99"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j99" type="fixed"><parent link="l98"/><child link="l99"/></joint>
<link name="l100"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j100" type="fixed"><parent link="l99"/><child link="l100"/></joint>
<link name="l101"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j101" type="fixed"><parent link="l100"/><child link="l101"/></joint>
<link name="l102"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j102" type="fixed"><parent link="l101"/><child link="l102"/></joint>
<link name="l103"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j103" type="fixed"><parent link="l102"/><child link="l103"/></joint>
<link name="l104"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j104" type="fixed"><parent link="l103"/><child link="l104"/></joint>
<link name="l105"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j105" type="fixed"><parent link="l104"/><child link="l105"/></joint>
<link name="l106"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j106" type="fixed"><parent link="l105"/><child link="l106"/></joint>
<link name="l107"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j107" type="fixed"><parent link="l106"/><child link="l107"/></joint>
<link name="l108"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j108" type="fixed"><parent link="l107"/><child link="l108"/></joint>
<link name="l109"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j109" type="fixed"><parent link="l108"/><child link="l109"/></joint>
<link name="l110"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j110" type="fixed"><parent link="l109"/><child link="l110"/></joint>
<link name="l111"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j111" type="fixed"><parent link="l110"/><child link="l111"/></joint>
<link name="l112"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j112" type="fixed"><parent link="l111"/><child link="l112"/></joint>
<link name="l113"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j113" type="fixed"><parent link="l112"/><child link="l113"/></joint>
<link name="l114"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j114" type="fixed"><parent link="l113"/><child link="l114"/></joint>
<link name="l115"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j115" type="fixed"><parent link="l114"/><child link="l115"/></joint>
<link name="l116"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j116" type="fixed"><parent link="l115"/><child link="l116"/></joint>
<link name="l117"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j117" type="fixed"><parent link="l116"/><child link="l117"/></joint>
<link name="l118"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j118" type="fixed"><parent link="l117"/><child link="l118"/></joint>
<link name="l119"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j119" type="fixed"><parent link="l118"/><child link="l119"/></joint>
<link name="l120"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j120" type="fixed"><parent link="l119"/><child link="l120"/></joint>
<link name="l121"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j121" type="fixed"><parent link="l120"/><child link="l121"/></joint>
<link name="l122"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j122" type="fixed"><parent link="l121"/><child link="l122"/></joint>
<link name="l123"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j123" type="fixed"><parent link="l122"/><child link="l123"/></joint>
<link name="l124"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j124" type="fixed"><parent link="l123"/><child link="l124"/></joint>
<link name="l125"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j125" type="fixed"><parent link="l124"/><child link="l125"/></joint>
<link name="l126"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j126" type="fixed"><parent link="l125"/><child link="l126"/></joint>
<link name="l127"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j127" type="fixed"><parent link="l126"/><child link="l127"/></joint>
<link name="l128"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j128" type="fixed"><parent link="l127"/><child link="l128"/></joint>
<link name="l129"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j129" type="fixed"><parent link="l128"/><child link="l129"/></joint>
<link name="l130"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j130" type="fixed"><parent link="l129"/><child link="l130"/></joint>
<link name="l131"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j131" type="fixed"><parent link="l130"/><child link="l131"/></joint>
<link name="l132"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j132" type="fixed"><parent link="l131"/><child link="l132"/></joint>
<link name="l133"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j133" type="fixed"><parent link="l132"/><child link="l133"/></joint>
<link name="l134"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j134" type="fixed"><parent link="l133"/><child link="l134"/></joint>
<link name="l135"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j135" type="fixed"><parent link="l134"/><child link="l135"/></joint>
<link name="l136"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j136" type="fixed"><parent link="l135"/><child link="l136"/></joint>
<link name="l137"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j137" type="fixed"><parent link="l136"/><child link="l137"/></joint>
<link name="l138"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j138" type="fixed"><parent link="l137"/><child link="l138"/></joint>
<link name="l139"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j139" type="fixed"><parent link="l138"/><child link="l139"/></joint>
<link name="l140"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j140" type="fixed"><parent link="l139"/><child link="l140"/></joint>
<link name="l141"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j141" type="fixed"><parent link="l140"/><child link="l141"/></joint>
<link name="l142"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j142" type="fixed"><parent link="l141"/><child link="l142"/></joint>
<link name="l143"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j143" type="fixed"><parent link="l142"/><child link="l143"/></joint>
<link name="l144"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j144" type="fixed"><parent link="l143"/><child link="l144"/></joint>
<link name="l145"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j145" type="fixed"><parent link="l144"/><child link="l145"/></joint>
<link name="l146"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j146" type="fixed"><parent link="l145"/><child link="l146"/></joint>
<link name="l147"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j147" type="fixed"><parent link="l146"/><child link="l147"/></joint>
<link name="l148"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j148" type="fixed"><parent link="l147"/><child link="l148"/></joint>
<link name="l149"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j149" type="fixed"><parent link="l148"/><child link="l149"/></joint>
<link name="l150"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j150" type="fixed"><parent link="l149"/><child link="l150"/></joint>
<link name="l151"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j151" type="fixed"><parent link="l150"/><child link="l151"/></joint>
<link name="l152"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j152" type="fixed"><parent link="l151"/><child link="l152"/></joint>
<link name="l153"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j153" type="fixed"><parent link="l152"/><child link="l153"/></joint>
<link name="l154"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j154" type="fixed"><parent link="l153"/><child link="l154"/></joint>
<link name="l155"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j155" type="fixed"><parent link="l154"/><child link="l155"/></joint>
<link name="l156"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j156" type="fixed"><parent link="l155"/><child link="l156"/></joint>
<link name="l157"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j157" type="fixed"><parent link="l156"/><child link="l157"/></joint>
<link name="l158"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j158" type="fixed"><parent link="l157"/><child link="l158"/></joint>
<link name="l159"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j159" type="fixed"><parent link="l158"/><child link="l159"/></joint>
<link name="l160"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j160" type="fixed"><parent link="l159"/><child link="l160"/></joint>
<link name="l161"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j161" type="fixed"><parent link="l160"/><child link="l161"/></joint>
<link name="l162"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j162" type="fixed"><parent link="l161"/><child link="l162"/></joint>
<link name="l163"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j163" type="fixed"><parent link="l162"/><child link="l163"/></joint>
<link name="l164"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j164" type="fixed"><parent link="l163"/><child link="l164"/></joint>
<link name="l165"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j165" type="fixed"><parent link="l164"/><child link="l165"/></joint>
<link name="l166"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j166" type="fixed"><parent link="l165"/><child link="l166"/></joint>
<link name="l167"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j167" type="fixed"><parent link="l166"/><child link="l167"/></joint>
<link name="l168"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j168" type="fixed"><parent link="l167"/><child link="l168"/></joint>
<link name="l169"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j169" type="fixed"><parent link="l168"/><child link="l169"/></joint>
<link name="l170"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j170" type="fixed"><parent link="l169"/><child link="l170"/></joint>
<link name="l171"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j171" type="fixed"><parent link="l170"/><child link="l171"/></joint>
<link name="l172"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j172" type="fixed"><parent link="l171"/><child link="l172"/></joint>
<link name="l173"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j173" type="fixed"><parent link="l172"/><child link="l173"/></joint>
<link name="l174"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j174" type="fixed"><parent link="l173"/><child link="l174"/></joint>
<link name="l175"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j175" type="fixed"><parent link="l174"/><child link="l175"/></joint>
<link name="l176"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j176" type="fixed"><parent link="l175"/><child link="l176"/></joint>
<link name="l177"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j177" type="fixed"><parent link="l176"/><child link="l177"/></joint>
<link name="l178"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j178" type="fixed"><parent link="l177"/><child link="l178"/></joint>
<link name="l179"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j179" type="fixed"><parent link="l178"/><child link="l179"/></joint>
<link name="l180"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j180" type="fixed"><parent link="l179"/><child link="l180"/></joint>
<link name="l181"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j181" type="fixed"><parent link="l180"/><child link="l181"/></joint>
<link name="l182"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j182" type="fixed"><parent link="l181"/><child link="l182"/></joint>
<link name="l183"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j183" type="fixed"><parent link="l182"/><child link="l183"/></joint>
<link name="l184"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j184" type="fixed"><parent link="l183"/><child link="l184"/></joint>
<link name="l185"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j185" type="fixed"><parent link="l184"/><child link="l185"/></joint>
<link name="l186"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j186" type="fixed"><parent link="l185"/><child link="l186"/></joint>
<link name="l187"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j187" type="fixed"><parent link="l186"/><child link="l187"/></joint>
<link name="l188"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j188" type="fixed"><parent link="l187"/><child link="l188"/></joint>
<link name="l189"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j189" type="fixed"><parent link="l188"/><child link="l189"/></joint>
<link name="l190"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j190" type="fixed"><parent link="l189"/><child link="l190"/></joint>
<link name="l191"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j191" type="fixed"><parent link="l190"/><child link="l191"/></joint>
<link name="l192"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j192" type="fixed"><parent link="l191"/><child link="l192"/></joint>
<link name="l193"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j193" type="fixed"><parent link="l192"/><child link="l193"/></joint>
<link name="l194"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j194" type="fixed"><parent link="l193"/><child link="l194"/></joint>
<link name="l195"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j195" type="fixed"><parent link="l194"/><child link="l195"/></joint>
<link name="l196"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j196" type="fixed"><parent link="l195"/><child link="l196"/></joint>
<link name="l197"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j197" type="fixed"><parent link="l196"/><child link="l197"/></joint>
<link name="l198"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j198" type="fixed"><parent link="l197"/><child link="l198"/></joint>
<link name="l199"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j199" type="fixed"><parent link="l198"/><child link="l199"/></joint>
<link name="l200"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j200" type="fixed"><parent link="l199"/><child link="l200"/></joint>
<link name="l201"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j201" type="fixed"><parent link="l200"/><child link="l201"/></joint>
<link name="l202"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j202" type="fixed"><parent link="l201"/><child link="l202"/></joint>
<link name="l203"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j203" type="fixed"><parent link="l202"/><child link="l203"/></joint>
<link name="l204"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j204" type="fixed"><parent link="l203"/><child link="l204"/></joint>
<link name="l205"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j205" type="fixed"><parent link="l204"/><child link="l205"/></joint>
<link name="l206"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j206" type="fixed"><parent link="l205"/><child link="l206"/></joint>
<link name="l207"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j207" type="fixed"><parent link="l206"/><child link="l207"/></joint>
<link name="l208"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j208" type="fixed"><parent link="l207"/><child link="l208"/></joint>
<link name="l209"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j209" type="fixed"><parent link="l208"/><child link="l209"/></joint>
<link name="l210"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j210" type="fixed"><parent link="l209"/><child link="l210"/></joint>
<link name="l211"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j211" type="fixed"><parent link="l210"/><child link="l211"/></joint>
<link name="l212"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j212" type="fixed"><parent link="l211"/><child link="l212"/></joint>
<link name="l213"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j213" type="fixed"><parent link="l212"/><child link="l213"/></joint>
<link name="l214"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j214" type="fixed"><parent link="l213"/><child link="l214"/></joint>
<link name="l215"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j215" type="fixed"><parent link="l214"/><child link="l215"/></joint>
<link name="l216"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j216" type="fixed"><parent link="l215"/><child link="l216"/></joint>
<link name="l217"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j217" type="fixed"><parent link="l216"/><child link="l217"/></joint>
<link name="l218"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j218" type="fixed"><parent link="l217"/><child link="l218"/></joint>
<link name="l219"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j219" type="fixed"><parent link="l218"/><child link="l219"/></joint>
<link name="l220"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j220" type="fixed"><parent link="l219"/><child link="l220"/></joint>
<link name="l221"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j221" type="fixed"><parent link="l220"/><child link="l221"/></joint>
<link name="l222"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j222" type="fixed"><parent link="l221"/><child link="l222"/></joint>
<link name="l223"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j223" type="fixed"><parent link="l222"/><child link="l223"/></joint>
<link name="l224"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j224" type="fixed"><parent link="l223"/><child link="l224"/></joint>
<link name="l225"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j225" type="fixed"><parent link="l224"/><child link="l225"/></joint>
<link name="l226"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j226" type="fixed"><parent link="l225"/><child link="l226"/></joint>
<link name="l227"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j227" type="fixed"><parent link="l226"/><child link="l227"/></joint>
<link name="l228"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j228" type="fixed"><parent link="l227"/><child link="l228"/></joint>
<link name="l229"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j229" type="fixed"><parent link="l228"/><child link="l229"/></joint>
<link name="l230"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j230" type="fixed"><parent link="l229"/><child link="l230"/></joint>
<link name="l231"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j231" type="fixed"><parent link="l230"/><child link="l231"/></joint>
<link name="l232"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j232" type="fixed"><parent link="l231"/><child link="l232"/></joint>
<link name="l233"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j233" type="fixed"><parent link="l232"/><child link="l233"/></joint>
<link name="l234"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j234" type="fixed"><parent link="l233"/><child link="l234"/></joint>
<link name="l235"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j235" type="fixed"><parent link="l234"/><child link="l235"/></joint>
<link name="l236"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j236" type="fixed"><parent link="l235"/><child link="l236"/></joint>
<link name="l237"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j237" type="fixed"><parent link="l236"/><child link="l237"/></joint>
<link name="l238"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j238" type="fixed"><parent link="l237"/><child link="l238"/></joint>
<link name="l239"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j239" type="fixed"><parent link="l238"/><child link="l239"/></joint>
<link name="l240"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j240" type="fixed"><parent link="l239"/><child link="l240"/></joint>
<link name="l241"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j241" type="fixed"><parent link="l240"/><child link="l241"/></joint>
<link name="l242"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j242" type="fixed"><parent link="l241"/><child link="l242"/></joint>
<link name="l243"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j243" type="fixed"><parent link="l242"/><child link="l243"/></joint>
<link name="l244"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j244" type="fixed"><parent link="l243"/><child link="l244"/></joint>
<link name="l245"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j245" type="fixed"><parent link="l244"/><child link="l245"/></joint>
<link name="l246"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j246" type="fixed"><parent link="l245"/><child link="l246"/></joint>
<link name="l247"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j247" type="fixed"><parent link="l246"/><child link="l247"/></joint>
<link name="l248"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j248" type="fixed"><parent link="l247"/><child link="l248"/></joint>
<link name="l249"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j249" type="fixed"><parent link="l248"/><child link="l249"/></joint>
<link name="l250"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j250" type="fixed"><parent link="l249"/><child link="l250"/></joint>
<link name="l251"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j251" type="fixed"><parent link="l250"/><child link="l251"/></joint>
<link name="l252"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j252" type="fixed"><parent link="l251"/><child link="l252"/></joint>
<link name="l253"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j253" type="fixed"><parent link="l252"/><child link="l253"/></joint>
<link name="l254"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j254" type="fixed"><parent link="l253"/><child link="l254"/></joint>
<link name="l255"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j255" type="fixed"><parent link="l254"/><child link="l255"/></joint>
<link name="l256"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j256" type="fixed"><parent link="l255"/><child link="l256"/></joint>
<link name="l257"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j257" type="fixed"><parent link="l256"/><child link="l257"/></joint>
<link name="l258"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j258" type="fixed"><parent link="l257"/><child link="l258"/></joint>
<link name="l259"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j259" type="fixed"><parent link="l258"/><child link="l259"/></joint>
<link name="l260"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j260" type="fixed"><parent link="l259"/><child link="l260"/></joint>
<link name="l261"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j261" type="fixed"><parent link="l260"/><child link="l261"/></joint>
<link name="l262"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j262" type="fixed"><parent link="l261"/><child link="l262"/></joint>
<link name="l263"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j263" type="fixed"><parent link="l262"/><child link="l263"/></joint>
<link name="l264"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j264" type="fixed"><parent link="l263"/><child link="l264"/></joint>
<link name="l265"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j265" type="fixed"><parent link="l264"/><child link="l265"/></joint>
<link name="l266"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j266" type="fixed"><parent link="l265"/><child link="l266"/></joint>
<link name="l267"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j267" type="fixed"><parent link="l266"/><child link="l267"/></joint>
<link name="l268"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j268" type="fixed"><parent link="l267"/><child link="l268"/></joint>
<link name="l269"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j269" type="fixed"><parent link="l268"/><child link="l269"/></joint>
<link name="l270"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j270" type="fixed"><parent link="l269"/><child link="l270"/></joint>
<link name="l271"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j271" type="fixed"><parent link="l270"/><child link="l271"/></joint>
<link name="l272"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j272" type="fixed"><parent link="l271"/><child link="l272"/></joint>
<link name="l273"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j273" type="fixed"><parent link="l272"/><child link="l273"/></joint>
<link name="l274"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j274" type="fixed"><parent link="l273"/><child link="l274"/></joint>
<link name="l275"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j275" type="fixed"><parent link="l274"/><child link="l275"/></joint>
<link name="l276"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j276" type="fixed"><parent link="l275"/><child link="l276"/></joint>
<link name="l277"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j277" type="fixed"><parent link="l276"/><child link="l277"/></joint>
<link name="l278"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j278" type="fixed"><parent link="l277"/><child link="l278"/></joint>
<link name="l279"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j279" type="fixed"><parent link="l278"/><child link="l279"/></joint>
<link name="l280"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j280" type="fixed"><parent link="l279"/><child link="l280"/></joint>
<link name="l281"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j281" type="fixed"><parent link="l280"/><child link="l281"/></joint>
<link name="l282"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j282" type="fixed"><parent link="l281"/><child link="l282"/></joint>
<link name="l283"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j283" type="fixed"><parent link="l282"/><child link="l283"/></joint>
<link name="l284"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j284" type="fixed"><parent link="l283"/><child link="l284"/></joint>
<link name="l285"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j285" type="fixed"><parent link="l284"/><child link="l285"/></joint>
<link name="l286"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j286" type="fixed"><parent link="l285"/><child link="l286"/></joint>
<link name="l287"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j287" type="fixed"><parent link="l286"/><child link="l287"/></joint>
<link name="l288"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j288" type="fixed"><parent link="l287"/><child link="l288"/></joint>
<link name="l289"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j289" type="fixed"><parent link="l288"/><child link="l289"/></joint>
<link name="l290"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j290" type="fixed"><parent link="l289"/><child link="l290"/></joint>
<link name="l291"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j291" type="fixed"><parent link="l290"/><child link="l291"/></joint>
<link name="l292"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j292" type="fixed"><parent link="l291"/><child link="l292"/></joint>
<link name="l293"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j293" type="fixed"><parent link="l292"/><child link="l293"/></joint>
<link name="l294"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j294" type="fixed"><parent link="l293"/><child link="l294"/></joint>
<link name="l295"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j295" type="fixed"><parent link="l294"/><child link="l295"/></joint>
<link name="l296"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j296" type="fixed"><parent link="l295"/><child link="l296"/></joint>
<link name="l297"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j297" type="fixed"><parent link="l296"/><child link="l297"/></joint>
<link name="l298"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j298" type="fixed"><parent link="l297"/><child link="l298"/></joint>
<link name="l299"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j299" type="fixed"><parent link="l298"/><child link="l299"/></joint>
<link name="l300"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j300" type="fixed"><parent link="l299"/><child link="l300"/></joint>
<link name="l301"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j301" type="fixed"><parent link="l300"/><child link="l301"/></joint>
<link name="l302"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j302" type="fixed"><parent link="l301"/><child link="l302"/></joint>
<link name="l303"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j303" type="fixed"><parent link="l302"/><child link="l303"/></joint>
<link name="l304"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j304" type="fixed"><parent link="l303"/><child link="l304"/></joint>
<link name="l305"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j305" type="fixed"><parent link="l304"/><child link="l305"/></joint>
<link name="l306"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j306" type="fixed"><parent link="l305"/><child link="l306"/></joint>
<link name="l307"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j307" type="fixed"><parent link="l306"/><child link="l307"/></joint>
<link name="l308"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j308" type="fixed"><parent link="l307"/><child link="l308"/></joint>
<link name="l309"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j309" type="fixed"><parent link="l308"/><child link="l309"/></joint>
<link name="l310"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j310" type="fixed"><parent link="l309"/><child link="l310"/></joint>
<link name="l311"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j311" type="fixed"><parent link="l310"/><child link="l311"/></joint>
<link name="l312"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j312" type="fixed"><parent link="l311"/><child link="l312"/></joint>
<link name="l313"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j313" type="fixed"><parent link="l312"/><child link="l313"/></joint>
<link name="l314"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j314" type="fixed"><parent link="l313"/><child link="l314"/></joint>
<link name="l315"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j315" type="fixed"><parent link="l314"/><child link="l315"/></joint>
<link name="l316"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j316" type="fixed"><parent link="l315"/><child link="l316"/></joint>
<link name="l317"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j317" type="fixed"><parent link="l316"/><child link="l317"/></joint>
<link name="l318"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j318" type="fixed"><parent link="l317"/><child link="l318"/></joint>
<link name="l319"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j319" type="fixed"><parent link="l318"/><child link="l319"/></joint>
<link name="l320"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j320" type="fixed"><parent link="l319"/><child link="l320"/></joint>
<link name="l321"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j321" type="fixed"><parent link="l320"/><child link="l321"/></joint>
<link name="l322"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j322" type="fixed"><parent link="l321"/><child link="l322"/></joint>
<link name="l323"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j323" type="fixed"><parent link="l322"/><child link="l323"/></joint>
<link name="l324"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j324" type="fixed"><parent link="l323"/><child link="l324"/></joint>
<link name="l325"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j325" type="fixed"><parent link="l324"/><child link="l325"/></joint>
<link name="l326"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j326" type="fixed"><parent link="l325"/><child link="l326"/></joint>
<link name="l327"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j327" type="fixed"><parent link="l326"/><child link="l327"/></joint>
<link name="l328"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j328" type="fixed"><parent link="l327"/><child link="l328"/></joint>
<link name="l329"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j329" type="fixed"><parent link="l328"/><child link="l329"/></joint>
<link name="l330"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j330" type="fixed"><parent link="l329"/><child link="l330"/></joint>
<link name="l331"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j331" type="fixed"><parent link="l330"/><child link="l331"/></joint>
<link name="l332"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j332" type="fixed"><parent link="l331"/><child link="l332"/></joint>
<link name="l333"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j333" type="fixed"><parent link="l332"/><child link="l333"/></joint>
<link name="l334"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j334" type="fixed"><parent link="l333"/><child link="l334"/></joint>
<link name="l335"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j335" type="fixed"><parent link="l334"/><child link="l335"/></joint>
<link name="l336"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j336" type="fixed"><parent link="l335"/><child link="l336"/></joint>
<link name="l337"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j337" type="fixed"><parent link="l336"/><child link="l337"/></joint>
<link name="l338"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j338" type="fixed"><parent link="l337"/><child link="l338"/></joint>
<link name="l339"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j339" type="fixed"><parent link="l338"/><child link="l339"/></joint>
<link name="l340"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j340" type="fixed"><parent link="l339"/><child link="l340"/></joint>
<link name="l341"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j341" type="fixed"><parent link="l340"/><child link="l341"/></joint>
<link name="l342"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j342" type="fixed"><parent link="l341"/><child link="l342"/></joint>
<link name="l343"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j343" type="fixed"><parent link="l342"/><child link="l343"/></joint>
<link name="l344"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j344" type="fixed"><parent link="l343"/><child link="l344"/></joint>
<link name="l345"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j345" type="fixed"><parent link="l344"/><child link="l345"/></joint>
<link name="l346"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j346" type="fixed"><parent link="l345"/><child link="l346"/></joint>
<link name="l347"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j347" type="fixed"><parent link="l346"/><child link="l347"/></joint>
<link name="l348"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j348" type="fixed"><parent link="l347"/><child link="l348"/></joint>
<link name="l349"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j349" type="fixed"><parent link="l348"/><child link="l349"/></joint>
<link name="l350"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j350" type="fixed"><parent link="l349"/><child link="l350"/></joint>
<link name="l351"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j351" type="fixed"><parent link="l350"/><child link="l351"/></joint>
<link name="l352"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j352" type="fixed"><parent link="l351"/><child link="l352"/></joint>
<link name="l353"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j353" type="fixed"><parent link="l352"/><child link="l353"/></joint>
<link name="l354"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j354" type="fixed"><parent link="l353"/><child link="l354"/></joint>
<link name="l355"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j355" type="fixed"><parent link="l354"/><child link="l355"/></joint>
<link name="l356"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j356" type="fixed"><parent link="l355"/><child link="l356"/></joint>
<link name="l357"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j357" type="fixed"><parent link="l356"/><child link="l357"/></joint>
<link name="l358"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j358" type="fixed"><parent link="l357"/><child link="l358"/></joint>
<link name="l359"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j359" type="fixed"><parent link="l358"/><child link="l359"/></joint>
<link name="l360"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j360" type="fixed"><parent link="l359"/><child link="l360"/></joint>
<link name="l361"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j361" type="fixed"><parent link="l360"/><child link="l361"/></joint>
<link name="l362"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j362" type="fixed"><parent link="l361"/><child link="l362"/></joint>
<link name="l363"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j363" type="fixed"><parent link="l362"/><child link="l363"/></joint>
<link name="l364"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j364" type="fixed"><parent link="l363"/><child link="l364"/></joint>
<link name="l365"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j365" type="fixed"><parent link="l364"/><child link="l365"/></joint>
<link name="l366"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j366" type="fixed"><parent link="l365"/><child link="l366"/></joint>
<link name="l367"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j367" type="fixed"><parent link="l366"/><child link="l367"/></joint>
<link name="l368"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j368" type="fixed"><parent link="l367"/><child link="l368"/></joint>
<link name="l369"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j369" type="fixed"><parent link="l368"/><child link="l369"/></joint>
<link name="l370"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j370" type="fixed"><parent link="l369"/><child link="l370"/></joint>
<link name="l371"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j371" type="fixed"><parent link="l370"/><child link="l371"/></joint>
<link name="l372"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j372" type="fixed"><parent link="l371"/><child link="l372"/></joint>
<link name="l373"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j373" type="fixed"><parent link="l372"/><child link="l373"/></joint>
<link name="l374"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j374" type="fixed"><parent link="l373"/><child link="l374"/></joint>
<link name="l375"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j375" type="fixed"><parent link="l374"/><child link="l375"/></joint>
<link name="l376"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j376" type="fixed"><parent link="l375"/><child link="l376"/></joint>
<link name="l377"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j377" type="fixed"><parent link="l376"/><child link="l377"/></joint>
<link name="l378"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j378" type="fixed"><parent link="l377"/><child link="l378"/></joint>
<link name="l379"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j379" type="fixed"><parent link="l378"/><child link="l379"/></joint>
<link name="l380"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j380" type="fixed"><parent link="l379"/><child link="l380"/></joint>
<link name="l381"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j381" type="fixed"><parent link="l380"/><child link="l381"/></joint>
<link name="l382"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j382" type="fixed"><parent link="l381"/><child link="l382"/></joint>
<link name="l383"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j383" type="fixed"><parent link="l382"/><child link="l383"/></joint>
<link name="l384"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j384" type="fixed"><parent link="l383"/><child link="l384"/></joint>
<link name="l385"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j385" type="fixed"><parent link="l384"/><child link="l385"/></joint>
<link name="l386"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j386" type="fixed"><parent link="l385"/><child link="l386"/></joint>
<link name="l387"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j387" type="fixed"><parent link="l386"/><child link="l387"/></joint>
<link name="l388"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j388" type="fixed"><parent link="l387"/><child link="l388"/></joint>
<link name="l389"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j389" type="fixed"><parent link="l388"/><child link="l389"/></joint>
<link name="l390"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j390" type="fixed"><parent link="l389"/><child link="l390"/></joint>
<link name="l391"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j391" type="fixed"><parent link="l390"/><child link="l391"/></joint>
<link name="l392"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j392" type="fixed"><parent link="l391"/><child link="l392"/></joint>
<link name="l393"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j393" type="fixed"><parent link="l392"/><child link="l393"/></joint>
<link name="l394"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j394" type="fixed"><parent link="l393"/><child link="l394"/></joint>
<link name="l395"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j395" type="fixed"><parent link="l394"/><child link="l395"/></joint>
<link name="l396"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j396" type="fixed"><parent link="l395"/><child link="l396"/></joint>
<link name="l397"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j397" type="fixed"><parent link="l396"/><child link="l397"/></joint>
<link name="l398"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j398" type="fixed"><parent link="l397"/><child link="l398"/></joint>
<link name="l399"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j399" type="fixed"><parent link="l398"/><child link="l399"/></joint>
<link name="l400"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j400" type="fixed"><parent link="l399"/><child link="l400"/></joint>
<link name="l401"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j401" type="fixed"><parent link="l400"/><child link="l401"/></joint>
<link name="l402"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j402" type="fixed"><parent link="l401"/><child link="l402"/></joint>
<link name="l403"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j403" type="fixed"><parent link="l402"/><child link="l403"/></joint>
<link name="l404"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j404" type="fixed"><parent link="l403"/><child link="l404"/></joint>
<link name="l405"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j405" type="fixed"><parent link="l404"/><child link="l405"/></joint>
<link name="l406"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j406" type="fixed"><parent link="l405"/><child link="l406"/></joint>
<link name="l407"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j407" type="fixed"><parent link="l406"/><child link="l407"/></joint>
<link name="l408"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j408" type="fixed"><parent link="l407"/><child link="l408"/></joint>
<link name="l409"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j409" type="fixed"><parent link="l408"/><child link="l409"/></joint>
<link name="l410"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j410" type="fixed"><parent link="l409"/><child link="l410"/></joint>
<link name="l411"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j411" type="fixed"><parent link="l410"/><child link="l411"/></joint>
<link name="l412"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j412" type="fixed"><parent link="l411"/><child link="l412"/></joint>
<link name="l413"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j413" type="fixed"><parent link="l412"/><child link="l413"/></joint>
<link name="l414"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j414" type="fixed"><parent link="l413"/><child link="l414"/></joint>
<link name="l415"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j415" type="fixed"><parent link="l414"/><child link="l415"/></joint>
<link name="l416"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j416" type="fixed"><parent link="l415"/><child link="l416"/></joint>
<link name="l417"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j417" type="fixed"><parent link="l416"/><child link="l417"/></joint>
<link name="l418"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j418" type="fixed"><parent link="l417"/><child link="l418"/></joint>
<link name="l419"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j419" type="fixed"><parent link="l418"/><child link="l419"/></joint>
<link name="l420"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j420" type="fixed"><parent link="l419"/><child link="l420"/></joint>
<link name="l421"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j421" type="fixed"><parent link="l420"/><child link="l421"/></joint>
<link name="l422"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j422" type="fixed"><parent link="l421"/><child link="l422"/></joint>
<link name="l423"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j423" type="fixed"><parent link="l422"/><child link="l423"/></joint>
<link name="l424"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j424" type="fixed"><parent link="l423"/><child link="l424"/></joint>
<link name="l425"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j425" type="fixed"><parent link="l424"/><child link="l425"/></joint>
<link name="l426"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j426" type="fixed"><parent link="l425"/><child link="l426"/></joint>
<link name="l427"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j427" type="fixed"><parent link="l426"/><child link="l427"/></joint>
<link name="l428"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j428" type="fixed"><parent link="l427"/><child link="l428"/></joint>
<link name="l429"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j429" type="fixed"><parent link="l428"/><child link="l429"/></joint>
<link name="l430"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j430" type="fixed"><parent link="l429"/><child link="l430"/></joint>
<link name="l431"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j431" type="fixed"><parent link="l430"/><child link="l431"/></joint>
<link name="l432"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j432" type="fixed"><parent link="l431"/><child link="l432"/></joint>
<link name="l433"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j433" type="fixed"><parent link="l432"/><child link="l433"/></joint>
<link name="l434"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j434" type="fixed"><parent link="l433"/><child link="l434"/></joint>
<link name="l435"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j435" type="fixed"><parent link="l434"/><child link="l435"/></joint>
<link name="l436"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j436" type="fixed"><parent link="l435"/><child link="l436"/></joint>
<link name="l437"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j437" type="fixed"><parent link="l436"/><child link="l437"/></joint>
<link name="l438"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j438" type="fixed"><parent link="l437"/><child link="l438"/></joint>
<link name="l439"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j439" type="fixed"><parent link="l438"/><child link="l439"/></joint>
<link name="l440"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j440" type="fixed"><parent link="l439"/><child link="l440"/></joint>
<link name="l441"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j441" type="fixed"><parent link="l440"/><child link="l441"/></joint>
<link name="l442"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j442" type="fixed"><parent link="l441"/><child link="l442"/></joint>
<link name="l443"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j443" type="fixed"><parent link="l442"/><child link="l443"/></joint>
<link name="l444"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j444" type="fixed"><parent link="l443"/><child link="l444"/></joint>
<link name="l445"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j445" type="fixed"><parent link="l444"/><child link="l445"/></joint>
<link name="l446"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j446" type="fixed"><parent link="l445"/><child link="l446"/></joint>
<link name="l447"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j447" type="fixed"><parent link="l446"/><child link="l447"/></joint>
<link name="l448"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j448" type="fixed"><parent link="l447"/><child link="l448"/></joint>
<link name="l449"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j449" type="fixed"><parent link="l448"/><child link="l449"/></joint>
<link name="l450"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j450" type="fixed"><parent link="l449"/><child link="l450"/></joint>
<link name="l451"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j451" type="fixed"><parent link="l450"/><child link="l451"/></joint>
<link name="l452"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j452" type="fixed"><parent link="l451"/><child link="l452"/></joint>
<link name="l453"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j453" type="fixed"><parent link="l452"/><child link="l453"/></joint>
<link name="l454"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j454" type="fixed"><parent link="l453"/><child link="l454"/></joint>
<link name="l455"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j455" type="fixed"><parent link="l454"/><child link="l455"/></joint>
<link name="l456"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j456" type="fixed"><parent link="l455"/><child link="l456"/></joint>
<link name="l457"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j457" type="fixed"><parent link="l456"/><child link="l457"/></joint>
<link name="l458"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j458" type="fixed"><parent link="l457"/><child link="l458"/></joint>
<link name="l459"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j459" type="fixed"><parent link="l458"/><child link="l459"/></joint>
<link name="l460"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j460" type="fixed"><parent link="l459"/><child link="l460"/></joint>
<link name="l461"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j461" type="fixed"><parent link="l460"/><child link="l461"/></joint>
<link name="l462"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j462" type="fixed"><parent link="l461"/><child link="l462"/></joint>
<link name="l463"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j463" type="fixed"><parent link="l462"/><child link="l463"/></joint>
<link name="l464"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j464" type="fixed"><parent link="l463"/><child link="l464"/></joint>
<link name="l465"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j465" type="fixed"><parent link="l464"/><child link="l465"/></joint>
<link name="l466"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j466" type="fixed"><parent link="l465"/><child link="l466"/></joint>
<link name="l467"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j467" type="fixed"><parent link="l466"/><child link="l467"/></joint>
<link name="l468"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j468" type="fixed"><parent link="l467"/><child link="l468"/></joint>
<link name="l469"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j469" type="fixed"><parent link="l468"/><child link="l469"/></joint>
<link name="l470"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j470" type="fixed"><parent link="l469"/><child link="l470"/></joint>
<link name="l471"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j471" type="fixed"><parent link="l470"/><child link="l471"/></joint>
<link name="l472"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j472" type="fixed"><parent link="l471"/><child link="l472"/></joint>
<link name="l473"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j473" type="fixed"><parent link="l472"/><child link="l473"/></joint>
<link name="l474"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j474" type="fixed"><parent link="l473"/><child link="l474"/></joint>
<link name="l475"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j475" type="fixed"><parent link="l474"/><child link="l475"/></joint>
<link name="l476"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j476" type="fixed"><parent link="l475"/><child link="l476"/></joint>
<link name="l477"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j477" type="fixed"><parent link="l476"/><child link="l477"/></joint>
<link name="l478"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j478" type="fixed"><parent link="l477"/><child link="l478"/></joint>
<link name="l479"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j479" type="fixed"><parent link="l478"/><child link="l479"/></joint>
<link name="l480"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j480" type="fixed"><parent link="l479"/><child link="l480"/></joint>
<link name="l481"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j481" type="fixed"><parent link="l480"/><child link="l481"/></joint>
<link name="l482"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j482" type="fixed"><parent link="l481"/><child link="l482"/></joint>
<link name="l483"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j483" type="fixed"><parent link="l482"/><child link="l483"/></joint>
<link name="l484"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j484" type="fixed"><parent link="l483"/><child link="l484"/></joint>
<link name="l485"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j485" type="fixed"><parent link="l484"/><child link="l485"/></joint>
<link name="l486"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j486" type="fixed"><parent link="l485"/><child link="l486"/></joint>
<link name="l487"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j487" type="fixed"><parent link="l486"/><child link="l487"/></joint>
<link name="l488"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j488" type="fixed"><parent link="l487"/><child link="l488"/></joint>
<link name="l489"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j489" type="fixed"><parent link="l488"/><child link="l489"/></joint>
<link name="l490"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j490" type="fixed"><parent link="l489"/><child link="l490"/></joint>
<link name="l491"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j491" type="fixed"><parent link="l490"/><child link="l491"/></joint>
<link name="l492"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j492" type="fixed"><parent link="l491"/><child link="l492"/></joint>
<link name="l493"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j493" type="fixed"><parent link="l492"/><child link="l493"/></joint>
<link name="l494"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j494" type="fixed"><parent link="l493"/><child link="l494"/></joint>
<link name="l495"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j495" type="fixed"><parent link="l494"/><child link="l495"/></joint>
<link name="l496"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j496" type="fixed"><parent link="l495"/><child link="l496"/></joint>
<link name="l497"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j497" type="fixed"><parent link="l496"/><child link="l497"/></joint>
<link name="l498"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j498" type="fixed"><parent link="l497"/><child link="l498"/></joint>
<link name="l499"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j499" type="fixed"><parent link="l498"/><child link="l499"/></joint>
<link name="l500"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j500" type="fixed"><parent link="l499"/><child link="l500"/></joint>
<link name="l501"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j501" type="fixed"><parent link="l500"/><child link="l501"/></joint>
<link name="l502"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j502" type="fixed"><parent link="l501"/><child link="l502"/></joint>
<link name="l503"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j503" type="fixed"><parent link="l502"/><child link="l503"/></joint>
<link name="l504"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j504" type="fixed"><parent link="l503"/><child link="l504"/></joint>
<link name="l505"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j505" type="fixed"><parent link="l504"/><child link="l505"/></joint>
<link name="l506"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j506" type="fixed"><parent link="l505"/><child link="l506"/></joint>
<link name="l507"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j507" type="fixed"><parent link="l506"/><child link="l507"/></joint>
<link name="l508"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j508" type="fixed"><parent link="l507"/><child link="l508"/></joint>
<link name="l509"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j509" type="fixed"><parent link="l508"/><child link="l509"/></joint>
<link name="l510"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j510" type="fixed"><parent link="l509"/><child link="l510"/></joint>
<link name="l511"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j511" type="fixed"><parent link="l510"/><child link="l511"/></joint>
<link name="l512"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j512" type="fixed"><parent link="l511"/><child link="l512"/></joint>
<link name="l513"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j513" type="fixed"><parent link="l512"/><child link="l513"/></joint>
<link name="l514"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j514" type="fixed"><parent link="l513"/><child link="l514"/></joint>
<link name="l515"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j515" type="fixed"><parent link="l514"/><child link="l515"/></joint>
<link name="l516"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j516" type="fixed"><parent link="l515"/><child link="l516"/></joint>
<link name="l517"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j517" type="fixed"><parent link="l516"/><child link="l517"/></joint>
<link name="l518"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j518" type="fixed"><parent link="l517"/><child link="l518"/></joint>
<link name="l519"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j519" type="fixed"><parent link="l518"/><child link="l519"/></joint>
<link name="l520"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j520" type="fixed"><parent link="l519"/><child link="l520"/></joint>
<link name="l521"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j521" type="fixed"><parent link="l520"/><child link="l521"/></joint>
<link name="l522"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j522" type="fixed"><parent link="l521"/><child link="l522"/></joint>
<link name="l523"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j523" type="fixed"><parent link="l522"/><child link="l523"/></joint>
<link name="l524"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j524" type="fixed"><parent link="l523"/><child link="l524"/></joint>
<link name="l525"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j525" type="fixed"><parent link="l524"/><child link="l525"/></joint>
<link name="l526"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j526" type="fixed"><parent link="l525"/><child link="l526"/></joint>
<link name="l527"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j527" type="fixed"><parent link="l526"/><child link="l527"/></joint>
<link name="l528"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j528" type="fixed"><parent link="l527"/><child link="l528"/></joint>
<link name="l529"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j529" type="fixed"><parent link="l528"/><child link="l529"/></joint>
<link name="l530"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j530" type="fixed"><parent link="l529"/><child link="l530"/></joint>
<link name="l531"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j531" type="fixed"><parent link="l530"/><child link="l531"/></joint>
<link name="l532"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j532" type="fixed"><parent link="l531"/><child link="l532"/></joint>
<link name="l533"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j533" type="fixed"><parent link="l532"/><child link="l533"/></joint>
<link name="l534"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j534" type="fixed"><parent link="l533"/><child link="l534"/></joint>
<link name="l535"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j535" type="fixed"><parent link="l534"/><child link="l535"/></joint>
<link name="l536"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j536" type="fixed"><parent link="l535"/><child link="l536"/></joint>
<link name="l537"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j537" type="fixed"><parent link="l536"/><child link="l537"/></joint>
<link name="l538"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j538" type="fixed"><parent link="l537"/><child link="l538"/></joint>
<link name="l539"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j539" type="fixed"><parent link="l538"/><child link="l539"/></joint>
<link name="l540"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j540" type="fixed"><parent link="l539"/><child link="l540"/></joint>
<link name="l541"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j541" type="fixed"><parent link="l540"/><child link="l541"/></joint>
<link name="l542"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j542" type="fixed"><parent link="l541"/><child link="l542"/></joint>
<link name="l543"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j543" type="fixed"><parent link="l542"/><child link="l543"/></joint>
<link name="l544"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j544" type="fixed"><parent link="l543"/><child link="l544"/></joint>
<link name="l545"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j545" type="fixed"><parent link="l544"/><child link="l545"/></joint>
<link name="l546"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j546" type="fixed"><parent link="l545"/><child link="l546"/></joint>
<link name="l547"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j547" type="fixed"><parent link="l546"/><child link="l547"/></joint>
<link name="l548"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j548" type="fixed"><parent link="l547"/><child link="l548"/></joint>
<link name="l549"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j549" type="fixed"><parent link="l548"/><child link="l549"/></joint>
<link name="l550"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j550" type="fixed"><parent link="l549"/><child link="l550"/></joint>
<link name="l551"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j551" type="fixed"><parent link="l550"/><child link="l551"/></joint>
<link name="l552"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j552" type="fixed"><parent link="l551"/><child link="l552"/></joint>
<link name="l553"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j553" type="fixed"><parent link="l552"/><child link="l553"/></joint>
<link name="l554"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j554" type="fixed"><parent link="l553"/><child link="l554"/></joint>
<link name="l555"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j555" type="fixed"><parent link="l554"/><child link="l555"/></joint>
<link name="l556"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j556" type="fixed"><parent link="l555"/><child link="l556"/></joint>
<link name="l557"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j557" type="fixed"><parent link="l556"/><child link="l557"/></joint>
<link name="l558"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j558" type="fixed"><parent link="l557"/><child link="l558"/></joint>
<link name="l559"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j559" type="fixed"><parent link="l558"/><child link="l559"/></joint>
<link name="l560"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j560" type="fixed"><parent link="l559"/><child link="l560"/></joint>
<link name="l561"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j561" type="fixed"><parent link="l560"/><child link="l561"/></joint>
<link name="l562"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j562" type="fixed"><parent link="l561"/><child link="l562"/></joint>
<link name="l563"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j563" type="fixed"><parent link="l562"/><child link="l563"/></joint>
<link name="l564"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j564" type="fixed"><parent link="l563"/><child link="l564"/></joint>
<link name="l565"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j565" type="fixed"><parent link="l564"/><child link="l565"/></joint>
<link name="l566"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j566" type="fixed"><parent link="l565"/><child link="l566"/></joint>
<link name="l567"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j567" type="fixed"><parent link="l566"/><child link="l567"/></joint>
<link name="l568"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j568" type="fixed"><parent link="l567"/><child link="l568"/></joint>
<link name="l569"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j569" type="fixed"><parent link="l568"/><child link="l569"/></joint>
<link name="l570"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j570" type="fixed"><parent link="l569"/><child link="l570"/></joint>
<link name="l571"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j571" type="fixed"><parent link="l570"/><child link="l571"/></joint>
<link name="l572"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j572" type="fixed"><parent link="l571"/><child link="l572"/></joint>
<link name="l573"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j573" type="fixed"><parent link="l572"/><child link="l573"/></joint>
<link name="l574"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j574" type="fixed"><parent link="l573"/><child link="l574"/></joint>
<link name="l575"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j575" type="fixed"><parent link="l574"/><child link="l575"/></joint>
<link name="l576"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j576" type="fixed"><parent link="l575"/><child link="l576"/></joint>
<link name="l577"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j577" type="fixed"><parent link="l576"/><child link="l577"/></joint>
<link name="l578"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j578" type="fixed"><parent link="l577"/><child link="l578"/></joint>
<link name="l579"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j579" type="fixed"><parent link="l578"/><child link="l579"/></joint>
<link name="l580"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j580" type="fixed"><parent link="l579"/><child link="l580"/></joint>
<link name="l581"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j581" type="fixed"><parent link="l580"/><child link="l581"/></joint>
<link name="l582"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j582" type="fixed"><parent link="l581"/><child link="l582"/></joint>
<link name="l583"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j583" type="fixed"><parent link="l582"/><child link="l583"/></joint>
<link name="l584"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j584" type="fixed"><parent link="l583"/><child link="l584"/></joint>
<link name="l585"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j585" type="fixed"><parent link="l584"/><child link="l585"/></joint>
<link name="l586"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j586" type="fixed"><parent link="l585"/><child link="l586"/></joint>
<link name="l587"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j587" type="fixed"><parent link="l586"/><child link="l587"/></joint>
<link name="l588"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j588" type="fixed"><parent link="l587"/><child link="l588"/></joint>
<link name="l589"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j589" type="fixed"><parent link="l588"/><child link="l589"/></joint>
<link name="l590"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j590" type="fixed"><parent link="l589"/><child link="l590"/></joint>
<link name="l591"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j591" type="fixed"><parent link="l590"/><child link="l591"/></joint>
<link name="l592"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j592" type="fixed"><parent link="l591"/><child link="l592"/></joint>
<link name="l593"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j593" type="fixed"><parent link="l592"/><child link="l593"/></joint>
<link name="l594"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j594" type="fixed"><parent link="l593"/><child link="l594"/></joint>
<link name="l595"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j595" type="fixed"><parent link="l594"/><child link="l595"/></joint>
<link name="l596"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j596" type="fixed"><parent link="l595"/><child link="l596"/></joint>
<link name="l597"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j597" type="fixed"><parent link="l596"/><child link="l597"/></joint>
<link name="l598"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j598" type="fixed"><parent link="l597"/><child link="l598"/></joint>
<link name="l599"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j599" type="fixed"><parent link="l598"/><child link="l599"/></joint>
<link name="l600"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j600" type="fixed"><parent link="l599"/><child link="l600"/></joint>
<link name="l601"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j601" type="fixed"><parent link="l600"/><child link="l601"/></joint>
<link name="l602"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j602" type="fixed"><parent link="l601"/><child link="l602"/></joint>
<link name="l603"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j603" type="fixed"><parent link="l602"/><child link="l603"/></joint>
<link name="l604"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j604" type="fixed"><parent link="l603"/><child link="l604"/></joint>
<link name="l605"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j605" type="fixed"><parent link="l604"/><child link="l605"/></joint>
<link name="l606"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j606" type="fixed"><parent link="l605"/><child link="l606"/></joint>
<link name="l607"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j607" type="fixed"><parent link="l606"/><child link="l607"/></joint>
<link name="l608"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j608" type="fixed"><parent link="l607"/><child link="l608"/></joint>
<link name="l609"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j609" type="fixed"><parent link="l608"/><child link="l609"/></joint>
<link name="l610"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j610" type="fixed"><parent link="l609"/><child link="l610"/></joint>
<link name="l611"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j611" type="fixed"><parent link="l610"/><child link="l611"/></joint>
<link name="l612"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j612" type="fixed"><parent link="l611"/><child link="l612"/></joint>
<link name="l613"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j613" type="fixed"><parent link="l612"/><child link="l613"/></joint>
<link name="l614"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j614" type="fixed"><parent link="l613"/><child link="l614"/></joint>
<link name="l615"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j615" type="fixed"><parent link="l614"/><child link="l615"/></joint>
<link name="l616"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j616" type="fixed"><parent link="l615"/><child link="l616"/></joint>
<link name="l617"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j617" type="fixed"><parent link="l616"/><child link="l617"/></joint>
<link name="l618"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j618" type="fixed"><parent link="l617"/><child link="l618"/></joint>
<link name="l619"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j619" type="fixed"><parent link="l618"/><child link="l619"/></joint>
<link name="l620"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j620" type="fixed"><parent link="l619"/><child link="l620"/></joint>
<link name="l621"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j621" type="fixed"><parent link="l620"/><child link="l621"/></joint>
<link name="l622"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j622" type="fixed"><parent link="l621"/><child link="l622"/></joint>
<link name="l623"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j623" type="fixed"><parent link="l622"/><child link="l623"/></joint>
<link name="l624"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j624" type="fixed"><parent link="l623"/><child link="l624"/></joint>
<link name="l625"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j625" type="fixed"><parent link="l624"/><child link="l625"/></joint>
<link name="l626"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j626" type="fixed"><parent link="l625"/><child link="l626"/></joint>
<link name="l627"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j627" type="fixed"><parent link="l626"/><child link="l627"/></joint>
<link name="l628"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j628" type="fixed"><parent link="l627"/><child link="l628"/></joint>
<link name="l629"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j629" type="fixed"><parent link="l628"/><child link="l629"/></joint>
<link name="l630"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j630" type="fixed"><parent link="l629"/><child link="l630"/></joint>
<link name="l631"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j631" type="fixed"><parent link="l630"/><child link="l631"/></joint>
<link name="l632"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j632" type="fixed"><parent link="l631"/><child link="l632"/></joint>
<link name="l633"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j633" type="fixed"><parent link="l632"/><child link="l633"/></joint>
<link name="l634"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j634" type="fixed"><parent link="l633"/><child link="l634"/></joint>
<link name="l635"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j635" type="fixed"><parent link="l634"/><child link="l635"/></joint>
<link name="l636"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j636" type="fixed"><parent link="l635"/><child link="l636"/></joint>
<link name="l637"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j637" type="fixed"><parent link="l636"/><child link="l637"/></joint>
<link name="l638"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j638" type="fixed"><parent link="l637"/><child link="l638"/></joint>
<link name="l639"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j639" type="fixed"><parent link="l638"/><child link="l639"/></joint>
<link name="l640"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j640" type="fixed"><parent link="l639"/><child link="l640"/></joint>
<link name="l641"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j641" type="fixed"><parent link="l640"/><child link="l641"/></joint>
<link name="l642"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j642" type="fixed"><parent link="l641"/><child link="l642"/></joint>
<link name="l643"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j643" type="fixed"><parent link="l642"/><child link="l643"/></joint>
<link name="l644"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j644" type="fixed"><parent link="l643"/><child link="l644"/></joint>
<link name="l645"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j645" type="fixed"><parent link="l644"/><child link="l645"/></joint>
<link name="l646"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j646" type="fixed"><parent link="l645"/><child link="l646"/></joint>
<link name="l647"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j647" type="fixed"><parent link="l646"/><child link="l647"/></joint>
<link name="l648"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j648" type="fixed"><parent link="l647"/><child link="l648"/></joint>
<link name="l649"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j649" type="fixed"><parent link="l648"/><child link="l649"/></joint>
<link name="l650"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j650" type="fixed"><parent link="l649"/><child link="l650"/></joint>
<link name="l651"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j651" type="fixed"><parent link="l650"/><child link="l651"/></joint>
<link name="l652"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j652" type="fixed"><parent link="l651"/><child link="l652"/></joint>
<link name="l653"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j653" type="fixed"><parent link="l652"/><child link="l653"/></joint>
<link name="l654"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j654" type="fixed"><parent link="l653"/><child link="l654"/></joint>
<link name="l655"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j655" type="fixed"><parent link="l654"/><child link="l655"/></joint>
<link name="l656"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j656" type="fixed"><parent link="l655"/><child link="l656"/></joint>
<link name="l657"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j657" type="fixed"><parent link="l656"/><child link="l657"/></joint>
<link name="l658"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j658" type="fixed"><parent link="l657"/><child link="l658"/></joint>
<link name="l659"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j659" type="fixed"><parent link="l658"/><child link="l659"/></joint>
<link name="l660"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j660" type="fixed"><parent link="l659"/><child link="l660"/></joint>
<link name="l661"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j661" type="fixed"><parent link="l660"/><child link="l661"/></joint>
<link name="l662"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j662" type="fixed"><parent link="l661"/><child link="l662"/></joint>
<link name="l663"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j663" type="fixed"><parent link="l662"/><child link="l663"/></joint>
<link name="l664"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j664" type="fixed"><parent link="l663"/><child link="l664"/></joint>
<link name="l665"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j665" type="fixed"><parent link="l664"/><child link="l665"/></joint>
<link name="l666"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j666" type="fixed"><parent link="l665"/><child link="l666"/></joint>
<link name="l667"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j667" type="fixed"><parent link="l666"/><child link="l667"/></joint>
<link name="l668"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j668" type="fixed"><parent link="l667"/><child link="l668"/></joint>
<link name="l669"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j669" type="fixed"><parent link="l668"/><child link="l669"/></joint>
<link name="l670"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j670" type="fixed"><parent link="l669"/><child link="l670"/></joint>
<link name="l671"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j671" type="fixed"><parent link="l670"/><child link="l671"/></joint>
<link name="l672"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j672" type="fixed"><parent link="l671"/><child link="l672"/></joint>
<link name="l673"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j673" type="fixed"><parent link="l672"/><child link="l673"/></joint>
<link name="l674"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j674" type="fixed"><parent link="l673"/><child link="l674"/></joint>
<link name="l675"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j675" type="fixed"><parent link="l674"/><child link="l675"/></joint>
<link name="l676"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j676" type="fixed"><parent link="l675"/><child link="l676"/></joint>
<link name="l677"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j677" type="fixed"><parent link="l676"/><child link="l677"/></joint>
<link name="l678"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j678" type="fixed"><parent link="l677"/><child link="l678"/></joint>
<link name="l679"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j679" type="fixed"><parent link="l678"/><child link="l679"/></joint>
<link name="l680"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j680" type="fixed"><parent link="l679"/><child link="l680"/></joint>
<link name="l681"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j681" type="fixed"><parent link="l680"/><child link="l681"/></joint>
<link name="l682"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j682" type="fixed"><parent link="l681"/><child link="l682"/></joint>
<link name="l683"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j683" type="fixed"><parent link="l682"/><child link="l683"/></joint>
<link name="l684"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j684" type="fixed"><parent link="l683"/><child link="l684"/></joint>
<link name="l685"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j685" type="fixed"><parent link="l684"/><child link="l685"/></joint>
<link name="l686"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j686" type="fixed"><parent link="l685"/><child link="l686"/></joint>
<link name="l687"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j687" type="fixed"><parent link="l686"/><child link="l687"/></joint>
<link name="l688"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j688" type="fixed"><parent link="l687"/><child link="l688"/></joint>
<link name="l689"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j689" type="fixed"><parent link="l688"/><child link="l689"/></joint>
<link name="l690"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j690" type="fixed"><parent link="l689"/><child link="l690"/></joint>
<link name="l691"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j691" type="fixed"><parent link="l690"/><child link="l691"/></joint>
<link name="l692"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j692" type="fixed"><parent link="l691"/><child link="l692"/></joint>
<link name="l693"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j693" type="fixed"><parent link="l692"/><child link="l693"/></joint>
<link name="l694"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j694" type="fixed"><parent link="l693"/><child link="l694"/></joint>
<link name="l695"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j695" type="fixed"><parent link="l694"/><child link="l695"/></joint>
<link name="l696"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j696" type="fixed"><parent link="l695"/><child link="l696"/></joint>
<link name="l697"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j697" type="fixed"><parent link="l696"/><child link="l697"/></joint>
<link name="l698"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j698" type="fixed"><parent link="l697"/><child link="l698"/></joint>
<link name="l699"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j699" type="fixed"><parent link="l698"/><child link="l699"/></joint>
<link name="l700"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j700" type="fixed"><parent link="l699"/><child link="l700"/></joint>
<link name="l701"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j701" type="fixed"><parent link="l700"/><child link="l701"/></joint>
<link name="l702"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j702" type="fixed"><parent link="l701"/><child link="l702"/></joint>
<link name="l703"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j703" type="fixed"><parent link="l702"/><child link="l703"/></joint>
<link name="l704"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j704" type="fixed"><parent link="l703"/><child link="l704"/></joint>
<link name="l705"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j705" type="fixed"><parent link="l704"/><child link="l705"/></joint>
<link name="l706"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j706" type="fixed"><parent link="l705"/><child link="l706"/></joint>
<link name="l707"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j707" type="fixed"><parent link="l706"/><child link="l707"/></joint>
<link name="l708"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j708" type="fixed"><parent link="l707"/><child link="l708"/></joint>
<link name="l709"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j709" type="fixed"><parent link="l708"/><child link="l709"/></joint>
<link name="l710"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j710" type="fixed"><parent link="l709"/><child link="l710"/></joint>
<link name="l711"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j711" type="fixed"><parent link="l710"/><child link="l711"/></joint>
<link name="l712"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j712" type="fixed"><parent link="l711"/><child link="l712"/></joint>
<link name="l713"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j713" type="fixed"><parent link="l712"/><child link="l713"/></joint>
<link name="l714"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j714" type="fixed"><parent link="l713"/><child link="l714"/></joint>
<link name="l715"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j715" type="fixed"><parent link="l714"/><child link="l715"/></joint>
<link name="l716"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j716" type="fixed"><parent link="l715"/><child link="l716"/></joint>
<link name="l717"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j717" type="fixed"><parent link="l716"/><child link="l717"/></joint>
<link name="l718"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j718" type="fixed"><parent link="l717"/><child link="l718"/></joint>
<link name="l719"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j719" type="fixed"><parent link="l718"/><child link="l719"/></joint>
<link name="l720"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j720" type="fixed"><parent link="l719"/><child link="l720"/></joint>
<link name="l721"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j721" type="fixed"><parent link="l720"/><child link="l721"/></joint>
<link name="l722"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j722" type="fixed"><parent link="l721"/><child link="l722"/></joint>
<link name="l723"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j723" type="fixed"><parent link="l722"/><child link="l723"/></joint>
<link name="l724"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j724" type="fixed"><parent link="l723"/><child link="l724"/></joint>
<link name="l725"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j725" type="fixed"><parent link="l724"/><child link="l725"/></joint>
<link name="l726"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j726" type="fixed"><parent link="l725"/><child link="l726"/></joint>
<link name="l727"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j727" type="fixed"><parent link="l726"/><child link="l727"/></joint>
<link name="l728"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j728" type="fixed"><parent link="l727"/><child link="l728"/></joint>
<link name="l729"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j729" type="fixed"><parent link="l728"/><child link="l729"/></joint>
<link name="l730"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j730" type="fixed"><parent link="l729"/><child link="l730"/></joint>
<link name="l731"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j731" type="fixed"><parent link="l730"/><child link="l731"/></joint>
<link name="l732"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j732" type="fixed"><parent link="l731"/><child link="l732"/></joint>
<link name="l733"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j733" type="fixed"><parent link="l732"/><child link="l733"/></joint>
<link name="l734"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j734" type="fixed"><parent link="l733"/><child link="l734"/></joint>
<link name="l735"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j735" type="fixed"><parent link="l734"/><child link="l735"/></joint>
<link name="l736"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j736" type="fixed"><parent link="l735"/><child link="l736"/></joint>
<link name="l737"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j737" type="fixed"><parent link="l736"/><child link="l737"/></joint>
<link name="l738"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j738" type="fixed"><parent link="l737"/><child link="l738"/></joint>
<link name="l739"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j739" type="fixed"><parent link="l738"/><child link="l739"/></joint>
<link name="l740"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j740" type="fixed"><parent link="l739"/><child link="l740"/></joint>
<link name="l741"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j741" type="fixed"><parent link="l740"/><child link="l741"/></joint>
<link name="l742"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j742" type="fixed"><parent link="l741"/><child link="l742"/></joint>
<link name="l743"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j743" type="fixed"><parent link="l742"/><child link="l743"/></joint>
<link name="l744"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j744" type="fixed"><parent link="l743"/><child link="l744"/></joint>
<link name="l745"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j745" type="fixed"><parent link="l744"/><child link="l745"/></joint>
<link name="l746"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j746" type="fixed"><parent link="l745"/><child link="l746"/></joint>
<link name="l747"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j747" type="fixed"><parent link="l746"/><child link="l747"/></joint>
<link name="l748"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j748" type="fixed"><parent link="l747"/><child link="l748"/></joint>
<link name="l749"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j749" type="fixed"><parent link="l748"/><child link="l749"/></joint>
<link name="l750"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j750" type="fixed"><parent link="l749"/><child link="l750"/></joint>
<link name="l751"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j751" type="fixed"><parent link="l750"/><child link="l751"/></joint>
<link name="l752"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j752" type="fixed"><parent link="l751"/><child link="l752"/></joint>
<link name="l753"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j753" type="fixed"><parent link="l752"/><child link="l753"/></joint>
<link name="l754"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j754" type="fixed"><parent link="l753"/><child link="l754"/></joint>
<link name="l755"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j755" type="fixed"><parent link="l754"/><child link="l755"/></joint>
<link name="l756"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j756" type="fixed"><parent link="l755"/><child link="l756"/></joint>
<link name="l757"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j757" type="fixed"><parent link="l756"/><child link="l757"/></joint>
<link name="l758"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j758" type="fixed"><parent link="l757"/><child link="l758"/></joint>
<link name="l759"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j759" type="fixed"><parent link="l758"/><child link="l759"/></joint>
<link name="l760"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j760" type="fixed"><parent link="l759"/><child link="l760"/></joint>
<link name="l761"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j761" type="fixed"><parent link="l760"/><child link="l761"/></joint>
<link name="l762"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j762" type="fixed"><parent link="l761"/><child link="l762"/></joint>
<link name="l763"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j763" type="fixed"><parent link="l762"/><child link="l763"/></joint>
<link name="l764"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j764" type="fixed"><parent link="l763"/><child link="l764"/></joint>
<link name="l765"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j765" type="fixed"><parent link="l764"/><child link="l765"/></joint>
<link name="l766"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j766" type="fixed"><parent link="l765"/><child link="l766"/></joint>
<link name="l767"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j767" type="fixed"><parent link="l766"/><child link="l767"/></joint>
<link name="l768"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j768" type="fixed"><parent link="l767"/><child link="l768"/></joint>
<link name="l769"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j769" type="fixed"><parent link="l768"/><child link="l769"/></joint>
<link name="l770"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j770" type="fixed"><parent link="l769"/><child link="l770"/></joint>
<link name="l771"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j771" type="fixed"><parent link="l770"/><child link="l771"/></joint>
<link name="l772"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j772" type="fixed"><parent link="l771"/><child link="l772"/></joint>
<link name="l773"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j773" type="fixed"><parent link="l772"/><child link="l773"/></joint>
<link name="l774"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j774" type="fixed"><parent link="l773"/><child link="l774"/></joint>
<link name="l775"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j775" type="fixed"><parent link="l774"/><child link="l775"/></joint>
<link name="l776"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j776" type="fixed"><parent link="l775"/><child link="l776"/></joint>
<link name="l777"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j777" type="fixed"><parent link="l776"/><child link="l777"/></joint>
<link name="l778"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j778" type="fixed"><parent link="l777"/><child link="l778"/></joint>
<link name="l779"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j779" type="fixed"><parent link="l778"/><child link="l779"/></joint>
<link name="l780"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j780" type="fixed"><parent link="l779"/><child link="l780"/></joint>
<link name="l781"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j781" type="fixed"><parent link="l780"/><child link="l781"/></joint>
<link name="l782"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j782" type="fixed"><parent link="l781"/><child link="l782"/></joint>
<link name="l783"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j783" type="fixed"><parent link="l782"/><child link="l783"/></joint>
<link name="l784"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j784" type="fixed"><parent link="l783"/><child link="l784"/></joint>
<link name="l785"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j785" type="fixed"><parent link="l784"/><child link="l785"/></joint>
<link name="l786"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j786" type="fixed"><parent link="l785"/><child link="l786"/></joint>
<link name="l787"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j787" type="fixed"><parent link="l786"/><child link="l787"/></joint>
<link name="l788"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j788" type="fixed"><parent link="l787"/><child link="l788"/></joint>
<link name="l789"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j789" type="fixed"><parent link="l788"/><child link="l789"/></joint>
<link name="l790"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j790" type="fixed"><parent link="l789"/><child link="l790"/></joint>
<link name="l791"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j791" type="fixed"><parent link="l790"/><child link="l791"/></joint>
<link name="l792"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j792" type="fixed"><parent link="l791"/><child link="l792"/></joint>
<link name="l793"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j793" type="fixed"><parent link="l792"/><child link="l793"/></joint>
<link name="l794"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j794" type="fixed"><parent link="l793"/><child link="l794"/></joint>
<link name="l795"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j795" type="fixed"><parent link="l794"/><child link="l795"/></joint>
<link name="l796"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j796" type="fixed"><parent link="l795"/><child link="l796"/></joint>
<link name="l797"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j797" type="fixed"><parent link="l796"/><child link="l797"/></joint>
<link name="l798"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j798" type="fixed"><parent link="l797"/><child link="l798"/></joint>
<link name="l799"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j799" type="fixed"><parent link="l798"/><child link="l799"/></joint>
<link name="l800"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j800" type="fixed"><parent link="l799"/><child link="l800"/></joint>
<link name="l801"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j801" type="fixed"><parent link="l800"/><child link="l801"/></joint>
<link name="l802"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j802" type="fixed"><parent link="l801"/><child link="l802"/></joint>
<link name="l803"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j803" type="fixed"><parent link="l802"/><child link="l803"/></joint>
<link name="l804"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j804" type="fixed"><parent link="l803"/><child link="l804"/></joint>
<link name="l805"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j805" type="fixed"><parent link="l804"/><child link="l805"/></joint>
<link name="l806"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j806" type="fixed"><parent link="l805"/><child link="l806"/></joint>
<link name="l807"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j807" type="fixed"><parent link="l806"/><child link="l807"/></joint>
<link name="l808"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j808" type="fixed"><parent link="l807"/><child link="l808"/></joint>
<link name="l809"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j809" type="fixed"><parent link="l808"/><child link="l809"/></joint>
<link name="l810"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j810" type="fixed"><parent link="l809"/><child link="l810"/></joint>
<link name="l811"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j811" type="fixed"><parent link="l810"/><child link="l811"/></joint>
<link name="l812"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j812" type="fixed"><parent link="l811"/><child link="l812"/></joint>
<link name="l813"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j813" type="fixed"><parent link="l812"/><child link="l813"/></joint>
<link name="l814"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j814" type="fixed"><parent link="l813"/><child link="l814"/></joint>
<link name="l815"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j815" type="fixed"><parent link="l814"/><child link="l815"/></joint>
<link name="l816"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j816" type="fixed"><parent link="l815"/><child link="l816"/></joint>
<link name="l817"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j817" type="fixed"><parent link="l816"/><child link="l817"/></joint>
<link name="l818"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j818" type="fixed"><parent link="l817"/><child link="l818"/></joint>
<link name="l819"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j819" type="fixed"><parent link="l818"/><child link="l819"/></joint>
<link name="l820"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j820" type="fixed"><parent link="l819"/><child link="l820"/></joint>
<link name="l821"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j821" type="fixed"><parent link="l820"/><child link="l821"/></joint>
<link name="l822"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j822" type="fixed"><parent link="l821"/><child link="l822"/></joint>
<link name="l823"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j823" type="fixed"><parent link="l822"/><child link="l823"/></joint>
<link name="l824"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j824" type="fixed"><parent link="l823"/><child link="l824"/></joint>
<link name="l825"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j825" type="fixed"><parent link="l824"/><child link="l825"/></joint>
<link name="l826"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j826" type="fixed"><parent link="l825"/><child link="l826"/></joint>
<link name="l827"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j827" type="fixed"><parent link="l826"/><child link="l827"/></joint>
<link name="l828"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j828" type="fixed"><parent link="l827"/><child link="l828"/></joint>
<link name="l829"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j829" type="fixed"><parent link="l828"/><child link="l829"/></joint>
<link name="l830"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j830" type="fixed"><parent link="l829"/><child link="l830"/></joint>
<link name="l831"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j831" type="fixed"><parent link="l830"/><child link="l831"/></joint>
<link name="l832"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j832" type="fixed"><parent link="l831"/><child link="l832"/></joint>
<link name="l833"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j833" type="fixed"><parent link="l832"/><child link="l833"/></joint>
<link name="l834"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j834" type="fixed"><parent link="l833"/><child link="l834"/></joint>
<link name="l835"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j835" type="fixed"><parent link="l834"/><child link="l835"/></joint>
<link name="l836"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j836" type="fixed"><parent link="l835"/><child link="l836"/></joint>
<link name="l837"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j837" type="fixed"><parent link="l836"/><child link="l837"/></joint>
<link name="l838"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j838" type="fixed"><parent link="l837"/><child link="l838"/></joint>
<link name="l839"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j839" type="fixed"><parent link="l838"/><child link="l839"/></joint>
<link name="l840"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j840" type="fixed"><parent link="l839"/><child link="l840"/></joint>
<link name="l841"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j841" type="fixed"><parent link="l840"/><child link="l841"/></joint>
<link name="l842"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j842" type="fixed"><parent link="l841"/><child link="l842"/></joint>
<link name="l843"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j843" type="fixed"><parent link="l842"/><child link="l843"/></joint>
<link name="l844"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j844" type="fixed"><parent link="l843"/><child link="l844"/></joint>
<link name="l845"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j845" type="fixed"><parent link="l844"/><child link="l845"/></joint>
<link name="l846"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j846" type="fixed"><parent link="l845"/><child link="l846"/></joint>
<link name="l847"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j847" type="fixed"><parent link="l846"/><child link="l847"/></joint>
<link name="l848"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j848" type="fixed"><parent link="l847"/><child link="l848"/></joint>
<link name="l849"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j849" type="fixed"><parent link="l848"/><child link="l849"/></joint>
<link name="l850"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j850" type="fixed"><parent link="l849"/><child link="l850"/></joint>
<link name="l851"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j851" type="fixed"><parent link="l850"/><child link="l851"/></joint>
<link name="l852"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j852" type="fixed"><parent link="l851"/><child link="l852"/></joint>
<link name="l853"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j853" type="fixed"><parent link="l852"/><child link="l853"/></joint>
<link name="l854"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j854" type="fixed"><parent link="l853"/><child link="l854"/></joint>
<link name="l855"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j855" type="fixed"><parent link="l854"/><child link="l855"/></joint>
<link name="l856"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j856" type="fixed"><parent link="l855"/><child link="l856"/></joint>
<link name="l857"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j857" type="fixed"><parent link="l856"/><child link="l857"/></joint>
<link name="l858"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j858" type="fixed"><parent link="l857"/><child link="l858"/></joint>
<link name="l859"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j859" type="fixed"><parent link="l858"/><child link="l859"/></joint>
<link name="l860"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j860" type="fixed"><parent link="l859"/><child link="l860"/></joint>
<link name="l861"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j861" type="fixed"><parent link="l860"/><child link="l861"/></joint>
<link name="l862"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j862" type="fixed"><parent link="l861"/><child link="l862"/></joint>
<link name="l863"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j863" type="fixed"><parent link="l862"/><child link="l863"/></joint>
<link name="l864"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j864" type="fixed"><parent link="l863"/><child link="l864"/></joint>
<link name="l865"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j865" type="fixed"><parent link="l864"/><child link="l865"/></joint>
<link name="l866"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j866" type="fixed"><parent link="l865"/><child link="l866"/></joint>
<link name="l867"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j867" type="fixed"><parent link="l866"/><child link="l867"/></joint>
<link name="l868"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j868" type="fixed"><parent link="l867"/><child link="l868"/></joint>
<link name="l869"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j869" type="fixed"><parent link="l868"/><child link="l869"/></joint>
<link name="l870"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j870" type="fixed"><parent link="l869"/><child link="l870"/></joint>
<link name="l871"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j871" type="fixed"><parent link="l870"/><child link="l871"/></joint>
<link name="l872"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j872" type="fixed"><parent link="l871"/><child link="l872"/></joint>
<link name="l873"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j873" type="fixed"><parent link="l872"/><child link="l873"/></joint>
<link name="l874"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j874" type="fixed"><parent link="l873"/><child link="l874"/></joint>
<link name="l875"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j875" type="fixed"><parent link="l874"/><child link="l875"/></joint>
<link name="l876"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j876" type="fixed"><parent link="l875"/><child link="l876"/></joint>
<link name="l877"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j877" type="fixed"><parent link="l876"/><child link="l877"/></joint>
<link name="l878"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j878" type="fixed"><parent link="l877"/><child link="l878"/></joint>
<link name="l879"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j879" type="fixed"><parent link="l878"/><child link="l879"/></joint>
<link name="l880"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j880" type="fixed"><parent link="l879"/><child link="l880"/></joint>
<link name="l881"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j881" type="fixed"><parent link="l880"/><child link="l881"/></joint>
<link name="l882"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j882" type="fixed"><parent link="l881"/><child link="l882"/></joint>
<link name="l883"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j883" type="fixed"><parent link="l882"/><child link="l883"/></joint>
<link name="l884"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j884" type="fixed"><parent link="l883"/><child link="l884"/></joint>
<link name="l885"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j885" type="fixed"><parent link="l884"/><child link="l885"/></joint>
<link name="l886"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j886" type="fixed"><parent link="l885"/><child link="l886"/></joint>
<link name="l887"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j887" type="fixed"><parent link="l886"/><child link="l887"/></joint>
<link name="l888"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j888" type="fixed"><parent link="l887"/><child link="l888"/></joint>
<link name="l889"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j889" type="fixed"><parent link="l888"/><child link="l889"/></joint>
<link name="l890"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j890" type="fixed"><parent link="l889"/><child link="l890"/></joint>
<link name="l891"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j891" type="fixed"><parent link="l890"/><child link="l891"/></joint>
<link name="l892"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j892" type="fixed"><parent link="l891"/><child link="l892"/></joint>
<link name="l893"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j893" type="fixed"><parent link="l892"/><child link="l893"/></joint>
<link name="l894"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j894" type="fixed"><parent link="l893"/><child link="l894"/></joint>
<link name="l895"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j895" type="fixed"><parent link="l894"/><child link="l895"/></joint>
<link name="l896"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j896" type="fixed"><parent link="l895"/><child link="l896"/></joint>
<link name="l897"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j897" type="fixed"><parent link="l896"/><child link="l897"/></joint>
<link name="l898"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j898" type="fixed"><parent link="l897"/><child link="l898"/></joint>
<link name="l899"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j899" type="fixed"><parent link="l898"/><child link="l899"/></joint>
<link name="l900"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j900" type="fixed"><parent link="l899"/><child link="l900"/></joint>
<link name="l901"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j901" type="fixed"><parent link="l900"/><child link="l901"/></joint>
<link name="l902"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j902" type="fixed"><parent link="l901"/><child link="l902"/></joint>
<link name="l903"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j903" type="fixed"><parent link="l902"/><child link="l903"/></joint>
<link name="l904"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j904" type="fixed"><parent link="l903"/><child link="l904"/></joint>
<link name="l905"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j905" type="fixed"><parent link="l904"/><child link="l905"/></joint>
<link name="l906"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j906" type="fixed"><parent link="l905"/><child link="l906"/></joint>
<link name="l907"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j907" type="fixed"><parent link="l906"/><child link="l907"/></joint>
<link name="l908"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j908" type="fixed"><parent link="l907"/><child link="l908"/></joint>
<link name="l909"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j909" type="fixed"><parent link="l908"/><child link="l909"/></joint>
<link name="l910"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j910" type="fixed"><parent link="l909"/><child link="l910"/></joint>
<link name="l911"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j911" type="fixed"><parent link="l910"/><child link="l911"/></joint>
<link name="l912"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j912" type="fixed"><parent link="l911"/><child link="l912"/></joint>
<link name="l913"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j913" type="fixed"><parent link="l912"/><child link="l913"/></joint>
<link name="l914"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j914" type="fixed"><parent link="l913"/><child link="l914"/></joint>
<link name="l915"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j915" type="fixed"><parent link="l914"/><child link="l915"/></joint>
<link name="l916"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j916" type="fixed"><parent link="l915"/><child link="l916"/></joint>
<link name="l917"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j917" type="fixed"><parent link="l916"/><child link="l917"/></joint>
<link name="l918"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j918" type="fixed"><parent link="l917"/><child link="l918"/></joint>
<link name="l919"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j919" type="fixed"><parent link="l918"/><child link="l919"/></joint>
<link name="l920"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j920" type="fixed"><parent link="l919"/><child link="l920"/></joint>
<link name="l921"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j921" type="fixed"><parent link="l920"/><child link="l921"/></joint>
<link name="l922"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j922" type="fixed"><parent link="l921"/><child link="l922"/></joint>
<link name="l923"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j923" type="fixed"><parent link="l922"/><child link="l923"/></joint>
<link name="l924"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j924" type="fixed"><parent link="l923"/><child link="l924"/></joint>
<link name="l925"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j925" type="fixed"><parent link="l924"/><child link="l925"/></joint>
<link name="l926"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j926" type="fixed"><parent link="l925"/><child link="l926"/></joint>
<link name="l927"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j927" type="fixed"><parent link="l926"/><child link="l927"/></joint>
<link name="l928"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j928" type="fixed"><parent link="l927"/><child link="l928"/></joint>
<link name="l929"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j929" type="fixed"><parent link="l928"/><child link="l929"/></joint>
<link name="l930"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j930" type="fixed"><parent link="l929"/><child link="l930"/></joint>
<link name="l931"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j931" type="fixed"><parent link="l930"/><child link="l931"/></joint>
<link name="l932"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j932" type="fixed"><parent link="l931"/><child link="l932"/></joint>
<link name="l933"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j933" type="fixed"><parent link="l932"/><child link="l933"/></joint>
<link name="l934"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j934" type="fixed"><parent link="l933"/><child link="l934"/></joint>
<link name="l935"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j935" type="fixed"><parent link="l934"/><child link="l935"/></joint>
<link name="l936"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j936" type="fixed"><parent link="l935"/><child link="l936"/></joint>
<link name="l937"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j937" type="fixed"><parent link="l936"/><child link="l937"/></joint>
<link name="l938"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j938" type="fixed"><parent link="l937"/><child link="l938"/></joint>
<link name="l939"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j939" type="fixed"><parent link="l938"/><child link="l939"/></joint>
<link name="l940"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j940" type="fixed"><parent link="l939"/><child link="l940"/></joint>
<link name="l941"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j941" type="fixed"><parent link="l940"/><child link="l941"/></joint>
<link name="l942"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j942" type="fixed"><parent link="l941"/><child link="l942"/></joint>
<link name="l943"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j943" type="fixed"><parent link="l942"/><child link="l943"/></joint>
<link name="l944"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j944" type="fixed"><parent link="l943"/><child link="l944"/></joint>
<link name="l945"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j945" type="fixed"><parent link="l944"/><child link="l945"/></joint>
<link name="l946"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j946" type="fixed"><parent link="l945"/><child link="l946"/></joint>
<link name="l947"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j947" type="fixed"><parent link="l946"/><child link="l947"/></joint>
<link name="l948"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j948" type="fixed"><parent link="l947"/><child link="l948"/></joint>
<link name="l949"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j949" type="fixed"><parent link="l948"/><child link="l949"/></joint>
<link name="l950"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j950" type="fixed"><parent link="l949"/><child link="l950"/></joint>
<link name="l951"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j951" type="fixed"><parent link="l950"/><child link="l951"/></joint>
<link name="l952"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j952" type="fixed"><parent link="l951"/><child link="l952"/></joint>
<link name="l953"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j953" type="fixed"><parent link="l952"/><child link="l953"/></joint>
<link name="l954"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j954" type="fixed"><parent link="l953"/><child link="l954"/></joint>
<link name="l955"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j955" type="fixed"><parent link="l954"/><child link="l955"/></joint>
<link name="l956"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j956" type="fixed"><parent link="l955"/><child link="l956"/></joint>
<link name="l957"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j957" type="fixed"><parent link="l956"/><child link="l957"/></joint>
<link name="l958"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j958" type="fixed"><parent link="l957"/><child link="l958"/></joint>
<link name="l959"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j959" type="fixed"><parent link="l958"/><child link="l959"/></joint>
<link name="l960"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j960" type="fixed"><parent link="l959"/><child link="l960"/></joint>
<link name="l961"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j961" type="fixed"><parent link="l960"/><child link="l961"/></joint>
<link name="l962"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j962" type="fixed"><parent link="l961"/><child link="l962"/></joint>
<link name="l963"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j963" type="fixed"><parent link="l962"/><child link="l963"/></joint>
<link name="l964"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j964" type="fixed"><parent link="l963"/><child link="l964"/></joint>
<link name="l965"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j965" type="fixed"><parent link="l964"/><child link="l965"/></joint>
<link name="l966"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j966" type="fixed"><parent link="l965"/><child link="l966"/></joint>
<link name="l967"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j967" type="fixed"><parent link="l966"/><child link="l967"/></joint>
<link name="l968"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j968" type="fixed"><parent link="l967"/><child link="l968"/></joint>
<link name="l969"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j969" type="fixed"><parent link="l968"/><child link="l969"/></joint>
<link name="l970"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j970" type="fixed"><parent link="l969"/><child link="l970"/></joint>
<link name="l971"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j971" type="fixed"><parent link="l970"/><child link="l971"/></joint>
<link name="l972"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j972" type="fixed"><parent link="l971"/><child link="l972"/></joint>
<link name="l973"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j973" type="fixed"><parent link="l972"/><child link="l973"/></joint>
<link name="l974"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j974" type="fixed"><parent link="l973"/><child link="l974"/></joint>
<link name="l975"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j975" type="fixed"><parent link="l974"/><child link="l975"/></joint>
<link name="l976"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j976" type="fixed"><parent link="l975"/><child link="l976"/></joint>
<link name="l977"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j977" type="fixed"><parent link="l976"/><child link="l977"/></joint>
<link name="l978"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j978" type="fixed"><parent link="l977"/><child link="l978"/></joint>
<link name="l979"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j979" type="fixed"><parent link="l978"/><child link="l979"/></joint>
<link name="l980"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j980" type="fixed"><parent link="l979"/><child link="l980"/></joint>
<link name="l981"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j981" type="fixed"><parent link="l980"/><child link="l981"/></joint>
<link name="l982"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j982" type="fixed"><parent link="l981"/><child link="l982"/></joint>
<link name="l983"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j983" type="fixed"><parent link="l982"/><child link="l983"/></joint>
<link name="l984"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j984" type="fixed"><parent link="l983"/><child link="l984"/></joint>
<link name="l985"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j985" type="fixed"><parent link="l984"/><child link="l985"/></joint>
<link name="l986"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j986" type="fixed"><parent link="l985"/><child link="l986"/></joint>
<link name="l987"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j987" type="fixed"><parent link="l986"/><child link="l987"/></joint>
<link name="l988"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j988" type="fixed"><parent link="l987"/><child link="l988"/></joint>
<link name="l989"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j989" type="fixed"><parent link="l988"/><child link="l989"/></joint>
<link name="l990"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j990" type="fixed"><parent link="l989"/><child link="l990"/></joint>
<link name="l991"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j991" type="fixed"><parent link="l990"/><child link="l991"/></joint>
<link name="l992"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j992" type="fixed"><parent link="l991"/><child link="l992"/></joint>
<link name="l993"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j993" type="fixed"><parent link="l992"/><child link="l993"/></joint>
<link name="l994"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j994" type="fixed"><parent link="l993"/><child link="l994"/></joint>
<link name="l995"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j995" type="fixed"><parent link="l994"/><child link="l995"/></joint>
<link name="l996"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j996" type="fixed"><parent link="l995"/><child link="l996"/></joint>
<link name="l997"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j997" type="fixed"><parent link="l996"/><child link="l997"/></joint>
<link name="l998"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j998" type="fixed"><parent link="l997"/><child link="l998"/></joint>
<link name="l999"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j999" type="fixed"><parent link="l998"/><child link="l999"/></joint>
<link name="l1000"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1000" type="fixed"><parent link="l999"/><child link="l1000"/></joint>
<link name="l1001"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1001" type="fixed"><parent link="l1000"/><child link="l1001"/></joint>
<link name="l1002"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1002" type="fixed"><parent link="l1001"/><child link="l1002"/></joint>
<link name="l1003"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1003" type="fixed"><parent link="l1002"/><child link="l1003"/></joint>
<link name="l1004"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1004" type="fixed"><parent link="l1003"/><child link="l1004"/></joint>
<link name="l1005"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1005" type="fixed"><parent link="l1004"/><child link="l1005"/></joint>
<link name="l1006"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1006" type="fixed"><parent link="l1005"/><child link="l1006"/></joint>
<link name="l1007"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1007" type="fixed"><parent link="l1006"/><child link="l1007"/></joint>
<link name="l1008"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1008" type="fixed"><parent link="l1007"/><child link="l1008"/></joint>
<link name="l1009"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1009" type="fixed"><parent link="l1008"/><child link="l1009"/></joint>
<link name="l1010"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1010" type="fixed"><parent link="l1009"/><child link="l1010"/></joint>
<link name="l1011"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1011" type="fixed"><parent link="l1010"/><child link="l1011"/></joint>
<link name="l1012"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1012" type="fixed"><parent link="l1011"/><child link="l1012"/></joint>
<link name="l1013"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1013" type="fixed"><parent link="l1012"/><child link="l1013"/></joint>
<link name="l1014"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1014" type="fixed"><parent link="l1013"/><child link="l1014"/></joint>
<link name="l1015"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1015" type="fixed"><parent link="l1014"/><child link="l1015"/></joint>
<link name="l1016"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1016" type="fixed"><parent link="l1015"/><child link="l1016"/></joint>
<link name="l1017"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1017" type="fixed"><parent link="l1016"/><child link="l1017"/></joint>
<link name="l1018"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1018" type="fixed"><parent link="l1017"/><child link="l1018"/></joint>
<link name="l1019"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1019" type="fixed"><parent link="l1018"/><child link="l1019"/></joint>
<link name="l1020"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1020" type="fixed"><parent link="l1019"/><child link="l1020"/></joint>
<link name="l1021"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1021" type="fixed"><parent link="l1020"/><child link="l1021"/></joint>
<link name="l1022"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1022" type="fixed"><parent link="l1021"/><child link="l1022"/></joint>
<link name="l1023"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1023" type="fixed"><parent link="l1022"/><child link="l1023"/></joint>
<link name="l1024"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1024" type="fixed"><parent link="l1023"/><child link="l1024"/></joint>
<link name="l1025"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1025" type="fixed"><parent link="l1024"/><child link="l1025"/></joint>
<link name="l1026"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1026" type="fixed"><parent link="l1025"/><child link="l1026"/></joint>
<link name="l1027"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1027" type="fixed"><parent link="l1026"/><child link="l1027"/></joint>
<link name="l1028"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1028" type="fixed"><parent link="l1027"/><child link="l1028"/></joint>
<link name="l1029"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1029" type="fixed"><parent link="l1028"/><child link="l1029"/></joint>
<link name="l1030"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1030" type="fixed"><parent link="l1029"/><child link="l1030"/></joint>
<link name="l1031"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1031" type="fixed"><parent link="l1030"/><child link="l1031"/></joint>
<link name="l1032"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1032" type="fixed"><parent link="l1031"/><child link="l1032"/></joint>
<link name="l1033"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1033" type="fixed"><parent link="l1032"/><child link="l1033"/></joint>
<link name="l1034"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1034" type="fixed"><parent link="l1033"/><child link="l1034"/></joint>
<link name="l1035"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1035" type="fixed"><parent link="l1034"/><child link="l1035"/></joint>
<link name="l1036"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1036" type="fixed"><parent link="l1035"/><child link="l1036"/></joint>
<link name="l1037"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1037" type="fixed"><parent link="l1036"/><child link="l1037"/></joint>
<link name="l1038"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1038" type="fixed"><parent link="l1037"/><child link="l1038"/></joint>
<link name="l1039"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1039" type="fixed"><parent link="l1038"/><child link="l1039"/></joint>
<link name="l1040"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1040" type="fixed"><parent link="l1039"/><child link="l1040"/></joint>
<link name="l1041"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1041" type="fixed"><parent link="l1040"/><child link="l1041"/></joint>
<link name="l1042"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1042" type="fixed"><parent link="l1041"/><child link="l1042"/></joint>
<link name="l1043"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1043" type="fixed"><parent link="l1042"/><child link="l1043"/></joint>
<link name="l1044"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1044" type="fixed"><parent link="l1043"/><child link="l1044"/></joint>
<link name="l1045"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1045" type="fixed"><parent link="l1044"/><child link="l1045"/></joint>
<link name="l1046"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1046" type="fixed"><parent link="l1045"/><child link="l1046"/></joint>
<link name="l1047"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1047" type="fixed"><parent link="l1046"/><child link="l1047"/></joint>
<link name="l1048"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1048" type="fixed"><parent link="l1047"/><child link="l1048"/></joint>
<link name="l1049"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1049" type="fixed"><parent link="l1048"/><child link="l1049"/></joint>
<link name="l1050"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1050" type="fixed"><parent link="l1049"/><child link="l1050"/></joint>
<link name="l1051"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1051" type="fixed"><parent link="l1050"/><child link="l1051"/></joint>
<link name="l1052"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1052" type="fixed"><parent link="l1051"/><child link="l1052"/></joint>
<link name="l1053"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1053" type="fixed"><parent link="l1052"/><child link="l1053"/></joint>
<link name="l1054"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1054" type="fixed"><parent link="l1053"/><child link="l1054"/></joint>
<link name="l1055"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1055" type="fixed"><parent link="l1054"/><child link="l1055"/></joint>
<link name="l1056"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1056" type="fixed"><parent link="l1055"/><child link="l1056"/></joint>
<link name="l1057"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1057" type="fixed"><parent link="l1056"/><child link="l1057"/></joint>
<link name="l1058"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1058" type="fixed"><parent link="l1057"/><child link="l1058"/></joint>
<link name="l1059"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1059" type="fixed"><parent link="l1058"/><child link="l1059"/></joint>
<link name="l1060"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1060" type="fixed"><parent link="l1059"/><child link="l1060"/></joint>
<link name="l1061"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1061" type="fixed"><parent link="l1060"/><child link="l1061"/></joint>
<link name="l1062"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1062" type="fixed"><parent link="l1061"/><child link="l1062"/></joint>
<link name="l1063"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1063" type="fixed"><parent link="l1062"/><child link="l1063"/></joint>
<link name="l1064"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1064" type="fixed"><parent link="l1063"/><child link="l1064"/></joint>
<link name="l1065"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1065" type="fixed"><parent link="l1064"/><child link="l1065"/></joint>
<link name="l1066"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1066" type="fixed"><parent link="l1065"/><child link="l1066"/></joint>
<link name="l1067"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1067" type="fixed"><parent link="l1066"/><child link="l1067"/></joint>
<link name="l1068"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1068" type="fixed"><parent link="l1067"/><child link="l1068"/></joint>
<link name="l1069"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1069" type="fixed"><parent link="l1068"/><child link="l1069"/></joint>
<link name="l1070"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1070" type="fixed"><parent link="l1069"/><child link="l1070"/></joint>
<link name="l1071"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1071" type="fixed"><parent link="l1070"/><child link="l1071"/></joint>
<link name="l1072"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1072" type="fixed"><parent link="l1071"/><child link="l1072"/></joint>
<link name="l1073"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1073" type="fixed"><parent link="l1072"/><child link="l1073"/></joint>
<link name="l1074"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1074" type="fixed"><parent link="l1073"/><child link="l1074"/></joint>
<link name="l1075"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1075" type="fixed"><parent link="l1074"/><child link="l1075"/></joint>
<link name="l1076"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1076" type="fixed"><parent link="l1075"/><child link="l1076"/></joint>
<link name="l1077"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1077" type="fixed"><parent link="l1076"/><child link="l1077"/></joint>
<link name="l1078"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1078" type="fixed"><parent link="l1077"/><child link="l1078"/></joint>
<link name="l1079"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1079" type="fixed"><parent link="l1078"/><child link="l1079"/></joint>
<link name="l1080"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1080" type="fixed"><parent link="l1079"/><child link="l1080"/></joint>
<link name="l1081"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1081" type="fixed"><parent link="l1080"/><child link="l1081"/></joint>
<link name="l1082"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1082" type="fixed"><parent link="l1081"/><child link="l1082"/></joint>
<link name="l1083"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1083" type="fixed"><parent link="l1082"/><child link="l1083"/></joint>
<link name="l1084"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1084" type="fixed"><parent link="l1083"/><child link="l1084"/></joint>
<link name="l1085"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1085" type="fixed"><parent link="l1084"/><child link="l1085"/></joint>
<link name="l1086"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1086" type="fixed"><parent link="l1085"/><child link="l1086"/></joint>
<link name="l1087"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1087" type="fixed"><parent link="l1086"/><child link="l1087"/></joint>
<link name="l1088"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1088" type="fixed"><parent link="l1087"/><child link="l1088"/></joint>
<link name="l1089"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1089" type="fixed"><parent link="l1088"/><child link="l1089"/></joint>
<link name="l1090"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1090" type="fixed"><parent link="l1089"/><child link="l1090"/></joint>
<link name="l1091"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1091" type="fixed"><parent link="l1090"/><child link="l1091"/></joint>
<link name="l1092"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1092" type="fixed"><parent link="l1091"/><child link="l1092"/></joint>
<link name="l1093"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1093" type="fixed"><parent link="l1092"/><child link="l1093"/></joint>
<link name="l1094"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1094" type="fixed"><parent link="l1093"/><child link="l1094"/></joint>
<link name="l1095"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1095" type="fixed"><parent link="l1094"/><child link="l1095"/></joint>
<link name="l1096"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1096" type="fixed"><parent link="l1095"/><child link="l1096"/></joint>
<link name="l1097"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1097" type="fixed"><parent link="l1096"/><child link="l1097"/></joint>
<link name="l1098"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1098" type="fixed"><parent link="l1097"/><child link="l1098"/></joint>
<link name="l1099"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1099" type="fixed"><parent link="l1098"/><child link="l1099"/></joint>
<link name="l1100"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1100" type="fixed"><parent link="l1099"/><child link="l1100"/></joint>
<link name="l1101"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1101" type="fixed"><parent link="l1100"/><child link="l1101"/></joint>
<link name="l1102"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1102" type="fixed"><parent link="l1101"/><child link="l1102"/></joint>
<link name="l1103"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1103" type="fixed"><parent link="l1102"/><child link="l1103"/></joint>
<link name="l1104"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1104" type="fixed"><parent link="l1103"/><child link="l1104"/></joint>
<link name="l1105"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1105" type="fixed"><parent link="l1104"/><child link="l1105"/></joint>
<link name="l1106"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1106" type="fixed"><parent link="l1105"/><child link="l1106"/></joint>
<link name="l1107"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1107" type="fixed"><parent link="l1106"/><child link="l1107"/></joint>
<link name="l1108"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1108" type="fixed"><parent link="l1107"/><child link="l1108"/></joint>
<link name="l1109"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1109" type="fixed"><parent link="l1108"/><child link="l1109"/></joint>
<link name="l1110"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1110" type="fixed"><parent link="l1109"/><child link="l1110"/></joint>
<link name="l1111"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1111" type="fixed"><parent link="l1110"/><child link="l1111"/></joint>
<link name="l1112"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1112" type="fixed"><parent link="l1111"/><child link="l1112"/></joint>
<link name="l1113"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1113" type="fixed"><parent link="l1112"/><child link="l1113"/></joint>
<link name="l1114"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1114" type="fixed"><parent link="l1113"/><child link="l1114"/></joint>
<link name="l1115"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1115" type="fixed"><parent link="l1114"/><child link="l1115"/></joint>
<link name="l1116"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1116" type="fixed"><parent link="l1115"/><child link="l1116"/></joint>
<link name="l1117"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1117" type="fixed"><parent link="l1116"/><child link="l1117"/></joint>
<link name="l1118"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1118" type="fixed"><parent link="l1117"/><child link="l1118"/></joint>
<link name="l1119"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1119" type="fixed"><parent link="l1118"/><child link="l1119"/></joint>
<link name="l1120"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1120" type="fixed"><parent link="l1119"/><child link="l1120"/></joint>
<link name="l1121"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1121" type="fixed"><parent link="l1120"/><child link="l1121"/></joint>
<link name="l1122"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1122" type="fixed"><parent link="l1121"/><child link="l1122"/></joint>
<link name="l1123"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1123" type="fixed"><parent link="l1122"/><child link="l1123"/></joint>
<link name="l1124"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1124" type="fixed"><parent link="l1123"/><child link="l1124"/></joint>
<link name="l1125"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1125" type="fixed"><parent link="l1124"/><child link="l1125"/></joint>
<link name="l1126"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1126" type="fixed"><parent link="l1125"/><child link="l1126"/></joint>
<link name="l1127"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1127" type="fixed"><parent link="l1126"/><child link="l1127"/></joint>
<link name="l1128"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1128" type="fixed"><parent link="l1127"/><child link="l1128"/></joint>
<link name="l1129"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1129" type="fixed"><parent link="l1128"/><child link="l1129"/></joint>
<link name="l1130"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1130" type="fixed"><parent link="l1129"/><child link="l1130"/></joint>
<link name="l1131"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1131" type="fixed"><parent link="l1130"/><child link="l1131"/></joint>
<link name="l1132"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1132" type="fixed"><parent link="l1131"/><child link="l1132"/></joint>
<link name="l1133"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1133" type="fixed"><parent link="l1132"/><child link="l1133"/></joint>
<link name="l1134"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1134" type="fixed"><parent link="l1133"/><child link="l1134"/></joint>
<link name="l1135"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1135" type="fixed"><parent link="l1134"/><child link="l1135"/></joint>
<link name="l1136"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1136" type="fixed"><parent link="l1135"/><child link="l1136"/></joint>
<link name="l1137"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1137" type="fixed"><parent link="l1136"/><child link="l1137"/></joint>
<link name="l1138"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1138" type="fixed"><parent link="l1137"/><child link="l1138"/></joint>
<link name="l1139"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1139" type="fixed"><parent link="l1138"/><child link="l1139"/></joint>
<link name="l1140"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1140" type="fixed"><parent link="l1139"/><child link="l1140"/></joint>
<link name="l1141"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1141" type="fixed"><parent link="l1140"/><child link="l1141"/></joint>
<link name="l1142"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1142" type="fixed"><parent link="l1141"/><child link="l1142"/></joint>
<link name="l1143"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1143" type="fixed"><parent link="l1142"/><child link="l1143"/></joint>
<link name="l1144"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1144" type="fixed"><parent link="l1143"/><child link="l1144"/></joint>
<link name="l1145"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1145" type="fixed"><parent link="l1144"/><child link="l1145"/></joint>
<link name="l1146"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1146" type="fixed"><parent link="l1145"/><child link="l1146"/></joint>
<link name="l1147"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1147" type="fixed"><parent link="l1146"/><child link="l1147"/></joint>
<link name="l1148"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1148" type="fixed"><parent link="l1147"/><child link="l1148"/></joint>
<link name="l1149"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1149" type="fixed"><parent link="l1148"/><child link="l1149"/></joint>
<link name="l1150"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1150" type="fixed"><parent link="l1149"/><child link="l1150"/></joint>
<link name="l1151"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1151" type="fixed"><parent link="l1150"/><child link="l1151"/></joint>
<link name="l1152"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1152" type="fixed"><parent link="l1151"/><child link="l1152"/></joint>
<link name="l1153"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1153" type="fixed"><parent link="l1152"/><child link="l1153"/></joint>
<link name="l1154"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1154" type="fixed"><parent link="l1153"/><child link="l1154"/></joint>
<link name="l1155"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1155" type="fixed"><parent link="l1154"/><child link="l1155"/></joint>
<link name="l1156"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1156" type="fixed"><parent link="l1155"/><child link="l1156"/></joint>
<link name="l1157"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1157" type="fixed"><parent link="l1156"/><child link="l1157"/></joint>
<link name="l1158"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1158" type="fixed"><parent link="l1157"/><child link="l1158"/></joint>
<link name="l1159"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1159" type="fixed"><parent link="l1158"/><child link="l1159"/></joint>
<link name="l1160"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1160" type="fixed"><parent link="l1159"/><child link="l1160"/></joint>
<link name="l1161"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1161" type="fixed"><parent link="l1160"/><child link="l1161"/></joint>
<link name="l1162"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1162" type="fixed"><parent link="l1161"/><child link="l1162"/></joint>
<link name="l1163"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1163" type="fixed"><parent link="l1162"/><child link="l1163"/></joint>
<link name="l1164"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1164" type="fixed"><parent link="l1163"/><child link="l1164"/></joint>
<link name="l1165"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1165" type="fixed"><parent link="l1164"/><child link="l1165"/></joint>
<link name="l1166"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1166" type="fixed"><parent link="l1165"/><child link="l1166"/></joint>
<link name="l1167"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1167" type="fixed"><parent link="l1166"/><child link="l1167"/></joint>
<link name="l1168"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1168" type="fixed"><parent link="l1167"/><child link="l1168"/></joint>
<link name="l1169"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1169" type="fixed"><parent link="l1168"/><child link="l1169"/></joint>
<link name="l1170"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1170" type="fixed"><parent link="l1169"/><child link="l1170"/></joint>
<link name="l1171"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1171" type="fixed"><parent link="l1170"/><child link="l1171"/></joint>
<link name="l1172"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1172" type="fixed"><parent link="l1171"/><child link="l1172"/></joint>
<link name="l1173"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1173" type="fixed"><parent link="l1172"/><child link="l1173"/></joint>
<link name="l1174"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1174" type="fixed"><parent link="l1173"/><child link="l1174"/></joint>
<link name="l1175"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1175" type="fixed"><parent link="l1174"/><child link="l1175"/></joint>
<link name="l1176"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1176" type="fixed"><parent link="l1175"/><child link="l1176"/></joint>
<link name="l1177"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1177" type="fixed"><parent link="l1176"/><child link="l1177"/></joint>
<link name="l1178"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1178" type="fixed"><parent link="l1177"/><child link="l1178"/></joint>
<link name="l1179"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1179" type="fixed"><parent link="l1178"/><child link="l1179"/></joint>
<link name="l1180"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1180" type="fixed"><parent link="l1179"/><child link="l1180"/></joint>
<link name="l1181"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1181" type="fixed"><parent link="l1180"/><child link="l1181"/></joint>
<link name="l1182"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1182" type="fixed"><parent link="l1181"/><child link="l1182"/></joint>
<link name="l1183"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1183" type="fixed"><parent link="l1182"/><child link="l1183"/></joint>
<link name="l1184"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1184" type="fixed"><parent link="l1183"/><child link="l1184"/></joint>
<link name="l1185"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1185" type="fixed"><parent link="l1184"/><child link="l1185"/></joint>
<link name="l1186"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1186" type="fixed"><parent link="l1185"/><child link="l1186"/></joint>
<link name="l1187"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1187" type="fixed"><parent link="l1186"/><child link="l1187"/></joint>
<link name="l1188"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1188" type="fixed"><parent link="l1187"/><child link="l1188"/></joint>
<link name="l1189"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1189" type="fixed"><parent link="l1188"/><child link="l1189"/></joint>
<link name="l1190"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1190" type="fixed"><parent link="l1189"/><child link="l1190"/></joint>
<link name="l1191"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1191" type="fixed"><parent link="l1190"/><child link="l1191"/></joint>
<link name="l1192"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1192" type="fixed"><parent link="l1191"/><child link="l1192"/></joint>
<link name="l1193"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1193" type="fixed"><parent link="l1192"/><child link="l1193"/></joint>
<link name="l1194"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1194" type="fixed"><parent link="l1193"/><child link="l1194"/></joint>
<link name="l1195"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1195" type="fixed"><parent link="l1194"/><child link="l1195"/></joint>
<link name="l1196"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1196" type="fixed"><parent link="l1195"/><child link="l1196"/></joint>
<link name="l1197"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1197" type="fixed"><parent link="l1196"/><child link="l1197"/></joint>
<link name="l1198"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1198" type="fixed"><parent link="l1197"/><child link="l1198"/></joint>
<link name="l1199"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1199" type="fixed"><parent link="l1198"/><child link="l1199"/></joint>
<link name="l1200"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1200" type="fixed"><parent link="l1199"/><child link="l1200"/></joint>
<link name="l1201"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1201" type="fixed"><parent link="l1200"/><child link="l1201"/></joint>
<link name="l1202"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1202" type="fixed"><parent link="l1201"/><child link="l1202"/></joint>
<link name="l1203"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1203" type="fixed"><parent link="l1202"/><child link="l1203"/></joint>
<link name="l1204"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1204" type="fixed"><parent link="l1203"/><child link="l1204"/></joint>
<link name="l1205"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1205" type="fixed"><parent link="l1204"/><child link="l1205"/></joint>
<link name="l1206"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1206" type="fixed"><parent link="l1205"/><child link="l1206"/></joint>
<link name="l1207"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1207" type="fixed"><parent link="l1206"/><child link="l1207"/></joint>
<link name="l1208"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1208" type="fixed"><parent link="l1207"/><child link="l1208"/></joint>
<link name="l1209"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1209" type="fixed"><parent link="l1208"/><child link="l1209"/></joint>
<link name="l1210"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1210" type="fixed"><parent link="l1209"/><child link="l1210"/></joint>
<link name="l1211"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1211" type="fixed"><parent link="l1210"/><child link="l1211"/></joint>
<link name="l1212"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1212" type="fixed"><parent link="l1211"/><child link="l1212"/></joint>
<link name="l1213"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1213" type="fixed"><parent link="l1212"/><child link="l1213"/></joint>
<link name="l1214"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1214" type="fixed"><parent link="l1213"/><child link="l1214"/></joint>
<link name="l1215"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1215" type="fixed"><parent link="l1214"/><child link="l1215"/></joint>
<link name="l1216"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1216" type="fixed"><parent link="l1215"/><child link="l1216"/></joint>
<link name="l1217"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1217" type="fixed"><parent link="l1216"/><child link="l1217"/></joint>
<link name="l1218"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1218" type="fixed"><parent link="l1217"/><child link="l1218"/></joint>
<link name="l1219"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1219" type="fixed"><parent link="l1218"/><child link="l1219"/></joint>
<link name="l1220"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1220" type="fixed"><parent link="l1219"/><child link="l1220"/></joint>
<link name="l1221"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1221" type="fixed"><parent link="l1220"/><child link="l1221"/></joint>
<link name="l1222"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1222" type="fixed"><parent link="l1221"/><child link="l1222"/></joint>
<link name="l1223"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1223" type="fixed"><parent link="l1222"/><child link="l1223"/></joint>
<link name="l1224"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1224" type="fixed"><parent link="l1223"/><child link="l1224"/></joint>
<link name="l1225"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1225" type="fixed"><parent link="l1224"/><child link="l1225"/></joint>
<link name="l1226"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1226" type="fixed"><parent link="l1225"/><child link="l1226"/></joint>
<link name="l1227"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1227" type="fixed"><parent link="l1226"/><child link="l1227"/></joint>
<link name="l1228"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1228" type="fixed"><parent link="l1227"/><child link="l1228"/></joint>
<link name="l1229"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1229" type="fixed"><parent link="l1228"/><child link="l1229"/></joint>
<link name="l1230"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1230" type="fixed"><parent link="l1229"/><child link="l1230"/></joint>
<link name="l1231"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1231" type="fixed"><parent link="l1230"/><child link="l1231"/></joint>
<link name="l1232"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1232" type="fixed"><parent link="l1231"/><child link="l1232"/></joint>
<link name="l1233"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1233" type="fixed"><parent link="l1232"/><child link="l1233"/></joint>
<link name="l1234"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1234" type="fixed"><parent link="l1233"/><child link="l1234"/></joint>
<link name="l1235"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1235" type="fixed"><parent link="l1234"/><child link="l1235"/></joint>
<link name="l1236"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1236" type="fixed"><parent link="l1235"/><child link="l1236"/></joint>
<link name="l1237"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1237" type="fixed"><parent link="l1236"/><child link="l1237"/></joint>
<link name="l1238"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1238" type="fixed"><parent link="l1237"/><child link="l1238"/></joint>
<link name="l1239"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1239" type="fixed"><parent link="l1238"/><child link="l1239"/></joint>
<link name="l1240"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1240" type="fixed"><parent link="l1239"/><child link="l1240"/></joint>
<link name="l1241"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1241" type="fixed"><parent link="l1240"/><child link="l1241"/></joint>
<link name="l1242"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1242" type="fixed"><parent link="l1241"/><child link="l1242"/></joint>
<link name="l1243"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1243" type="fixed"><parent link="l1242"/><child link="l1243"/></joint>
<link name="l1244"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1244" type="fixed"><parent link="l1243"/><child link="l1244"/></joint>
<link name="l1245"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1245" type="fixed"><parent link="l1244"/><child link="l1245"/></joint>
<link name="l1246"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1246" type="fixed"><parent link="l1245"/><child link="l1246"/></joint>
<link name="l1247"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1247" type="fixed"><parent link="l1246"/><child link="l1247"/></joint>
<link name="l1248"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1248" type="fixed"><parent link="l1247"/><child link="l1248"/></joint>
<link name="l1249"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1249" type="fixed"><parent link="l1248"/><child link="l1249"/></joint>
<link name="l1250"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1250" type="fixed"><parent link="l1249"/><child link="l1250"/></joint>
<link name="l1251"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1251" type="fixed"><parent link="l1250"/><child link="l1251"/></joint>
<link name="l1252"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1252" type="fixed"><parent link="l1251"/><child link="l1252"/></joint>
<link name="l1253"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1253" type="fixed"><parent link="l1252"/><child link="l1253"/></joint>
<link name="l1254"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1254" type="fixed"><parent link="l1253"/><child link="l1254"/></joint>
<link name="l1255"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1255" type="fixed"><parent link="l1254"/><child link="l1255"/></joint>
<link name="l1256"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1256" type="fixed"><parent link="l1255"/><child link="l1256"/></joint>
<link name="l1257"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1257" type="fixed"><parent link="l1256"/><child link="l1257"/></joint>
<link name="l1258"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1258" type="fixed"><parent link="l1257"/><child link="l1258"/></joint>
<link name="l1259"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1259" type="fixed"><parent link="l1258"/><child link="l1259"/></joint>
<link name="l1260"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1260" type="fixed"><parent link="l1259"/><child link="l1260"/></joint>
<link name="l1261"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1261" type="fixed"><parent link="l1260"/><child link="l1261"/></joint>
<link name="l1262"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1262" type="fixed"><parent link="l1261"/><child link="l1262"/></joint>
<link name="l1263"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1263" type="fixed"><parent link="l1262"/><child link="l1263"/></joint>
<link name="l1264"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1264" type="fixed"><parent link="l1263"/><child link="l1264"/></joint>
<link name="l1265"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1265" type="fixed"><parent link="l1264"/><child link="l1265"/></joint>
<link name="l1266"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1266" type="fixed"><parent link="l1265"/><child link="l1266"/></joint>
<link name="l1267"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1267" type="fixed"><parent link="l1266"/><child link="l1267"/></joint>
<link name="l1268"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1268" type="fixed"><parent link="l1267"/><child link="l1268"/></joint>
<link name="l1269"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1269" type="fixed"><parent link="l1268"/><child link="l1269"/></joint>
<link name="l1270"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1270" type="fixed"><parent link="l1269"/><child link="l1270"/></joint>
<link name="l1271"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1271" type="fixed"><parent link="l1270"/><child link="l1271"/></joint>
<link name="l1272"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1272" type="fixed"><parent link="l1271"/><child link="l1272"/></joint>
<link name="l1273"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1273" type="fixed"><parent link="l1272"/><child link="l1273"/></joint>
<link name="l1274"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1274" type="fixed"><parent link="l1273"/><child link="l1274"/></joint>
<link name="l1275"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1275" type="fixed"><parent link="l1274"/><child link="l1275"/></joint>
<link name="l1276"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1276" type="fixed"><parent link="l1275"/><child link="l1276"/></joint>
<link name="l1277"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1277" type="fixed"><parent link="l1276"/><child link="l1277"/></joint>
<link name="l1278"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1278" type="fixed"><parent link="l1277"/><child link="l1278"/></joint>
<link name="l1279"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1279" type="fixed"><parent link="l1278"/><child link="l1279"/></joint>
<link name="l1280"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1280" type="fixed"><parent link="l1279"/><child link="l1280"/></joint>
<link name="l1281"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1281" type="fixed"><parent link="l1280"/><child link="l1281"/></joint>
<link name="l1282"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1282" type="fixed"><parent link="l1281"/><child link="l1282"/></joint>
<link name="l1283"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1283" type="fixed"><parent link="l1282"/><child link="l1283"/></joint>
<link name="l1284"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1284" type="fixed"><parent link="l1283"/><child link="l1284"/></joint>
<link name="l1285"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1285" type="fixed"><parent link="l1284"/><child link="l1285"/></joint>
<link name="l1286"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1286" type="fixed"><parent link="l1285"/><child link="l1286"/></joint>
<link name="l1287"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1287" type="fixed"><parent link="l1286"/><child link="l1287"/></joint>
<link name="l1288"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1288" type="fixed"><parent link="l1287"/><child link="l1288"/></joint>
<link name="l1289"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1289" type="fixed"><parent link="l1288"/><child link="l1289"/></joint>
<link name="l1290"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1290" type="fixed"><parent link="l1289"/><child link="l1290"/></joint>
<link name="l1291"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1291" type="fixed"><parent link="l1290"/><child link="l1291"/></joint>
<link name="l1292"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1292" type="fixed"><parent link="l1291"/><child link="l1292"/></joint>
<link name="l1293"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1293" type="fixed"><parent link="l1292"/><child link="l1293"/></joint>
<link name="l1294"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1294" type="fixed"><parent link="l1293"/><child link="l1294"/></joint>
<link name="l1295"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1295" type="fixed"><parent link="l1294"/><child link="l1295"/></joint>
<link name="l1296"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1296" type="fixed"><parent link="l1295"/><child link="l1296"/></joint>
<link name="l1297"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1297" type="fixed"><parent link="l1296"/><child link="l1297"/></joint>
<link name="l1298"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1298" type="fixed"><parent link="l1297"/><child link="l1298"/></joint>
<link name="l1299"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1299" type="fixed"><parent link="l1298"/><child link="l1299"/></joint>
<link name="l1300"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1300" type="fixed"><parent link="l1299"/><child link="l1300"/></joint>
<link name="l1301"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1301" type="fixed"><parent link="l1300"/><child link="l1301"/></joint>
<link name="l1302"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1302" type="fixed"><parent link="l1301"/><child link="l1302"/></joint>
<link name="l1303"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1303" type="fixed"><parent link="l1302"/><child link="l1303"/></joint>
<link name="l1304"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1304" type="fixed"><parent link="l1303"/><child link="l1304"/></joint>
<link name="l1305"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1305" type="fixed"><parent link="l1304"/><child link="l1305"/></joint>
<link name="l1306"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1306" type="fixed"><parent link="l1305"/><child link="l1306"/></joint>
<link name="l1307"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1307" type="fixed"><parent link="l1306"/><child link="l1307"/></joint>
<link name="l1308"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1308" type="fixed"><parent link="l1307"/><child link="l1308"/></joint>
<link name="l1309"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1309" type="fixed"><parent link="l1308"/><child link="l1309"/></joint>
<link name="l1310"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1310" type="fixed"><parent link="l1309"/><child link="l1310"/></joint>
<link name="l1311"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1311" type="fixed"><parent link="l1310"/><child link="l1311"/></joint>
<link name="l1312"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1312" type="fixed"><parent link="l1311"/><child link="l1312"/></joint>
<link name="l1313"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1313" type="fixed"><parent link="l1312"/><child link="l1313"/></joint>
<link name="l1314"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1314" type="fixed"><parent link="l1313"/><child link="l1314"/></joint>
<link name="l1315"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1315" type="fixed"><parent link="l1314"/><child link="l1315"/></joint>
<link name="l1316"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1316" type="fixed"><parent link="l1315"/><child link="l1316"/></joint>
<link name="l1317"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1317" type="fixed"><parent link="l1316"/><child link="l1317"/></joint>
<link name="l1318"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1318" type="fixed"><parent link="l1317"/><child link="l1318"/></joint>
<link name="l1319"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1319" type="fixed"><parent link="l1318"/><child link="l1319"/></joint>
<link name="l1320"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1320" type="fixed"><parent link="l1319"/><child link="l1320"/></joint>
<link name="l1321"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1321" type="fixed"><parent link="l1320"/><child link="l1321"/></joint>
<link name="l1322"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1322" type="fixed"><parent link="l1321"/><child link="l1322"/></joint>
<link name="l1323"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1323" type="fixed"><parent link="l1322"/><child link="l1323"/></joint>
<link name="l1324"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1324" type="fixed"><parent link="l1323"/><child link="l1324"/></joint>
<link name="l1325"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1325" type="fixed"><parent link="l1324"/><child link="l1325"/></joint>
<link name="l1326"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1326" type="fixed"><parent link="l1325"/><child link="l1326"/></joint>
<link name="l1327"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1327" type="fixed"><parent link="l1326"/><child link="l1327"/></joint>
<link name="l1328"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1328" type="fixed"><parent link="l1327"/><child link="l1328"/></joint>
<link name="l1329"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1329" type="fixed"><parent link="l1328"/><child link="l1329"/></joint>
<link name="l1330"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1330" type="fixed"><parent link="l1329"/><child link="l1330"/></joint>
<link name="l1331"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1331" type="fixed"><parent link="l1330"/><child link="l1331"/></joint>
<link name="l1332"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1332" type="fixed"><parent link="l1331"/><child link="l1332"/></joint>
<link name="l1333"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1333" type="fixed"><parent link="l1332"/><child link="l1333"/></joint>
<link name="l1334"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1334" type="fixed"><parent link="l1333"/><child link="l1334"/></joint>
<link name="l1335"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1335" type="fixed"><parent link="l1334"/><child link="l1335"/></joint>
<link name="l1336"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1336" type="fixed"><parent link="l1335"/><child link="l1336"/></joint>
<link name="l1337"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1337" type="fixed"><parent link="l1336"/><child link="l1337"/></joint>
<link name="l1338"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1338" type="fixed"><parent link="l1337"/><child link="l1338"/></joint>
<link name="l1339"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1339" type="fixed"><parent link="l1338"/><child link="l1339"/></joint>
<link name="l1340"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1340" type="fixed"><parent link="l1339"/><child link="l1340"/></joint>
<link name="l1341"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1341" type="fixed"><parent link="l1340"/><child link="l1341"/></joint>
<link name="l1342"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1342" type="fixed"><parent link="l1341"/><child link="l1342"/></joint>
<link name="l1343"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1343" type="fixed"><parent link="l1342"/><child link="l1343"/></joint>
<link name="l1344"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1344" type="fixed"><parent link="l1343"/><child link="l1344"/></joint>
<link name="l1345"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1345" type="fixed"><parent link="l1344"/><child link="l1345"/></joint>
<link name="l1346"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1346" type="fixed"><parent link="l1345"/><child link="l1346"/></joint>
<link name="l1347"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1347" type="fixed"><parent link="l1346"/><child link="l1347"/></joint>
<link name="l1348"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1348" type="fixed"><parent link="l1347"/><child link="l1348"/></joint>
<link name="l1349"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1349" type="fixed"><parent link="l1348"/><child link="l1349"/></joint>
<link name="l1350"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1350" type="fixed"><parent link="l1349"/><child link="l1350"/></joint>
<link name="l1351"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1351" type="fixed"><parent link="l1350"/><child link="l1351"/></joint>
<link name="l1352"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1352" type="fixed"><parent link="l1351"/><child link="l1352"/></joint>
<link name="l1353"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1353" type="fixed"><parent link="l1352"/><child link="l1353"/></joint>
<link name="l1354"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1354" type="fixed"><parent link="l1353"/><child link="l1354"/></joint>
<link name="l1355"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1355" type="fixed"><parent link="l1354"/><child link="l1355"/></joint>
<link name="l1356"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1356" type="fixed"><parent link="l1355"/><child link="l1356"/></joint>
<link name="l1357"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1357" type="fixed"><parent link="l1356"/><child link="l1357"/></joint>
<link name="l1358"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1358" type="fixed"><parent link="l1357"/><child link="l1358"/></joint>
<link name="l1359"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1359" type="fixed"><parent link="l1358"/><child link="l1359"/></joint>
<link name="l1360"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1360" type="fixed"><parent link="l1359"/><child link="l1360"/></joint>
<link name="l1361"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1361" type="fixed"><parent link="l1360"/><child link="l1361"/></joint>
<link name="l1362"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1362" type="fixed"><parent link="l1361"/><child link="l1362"/></joint>
<link name="l1363"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1363" type="fixed"><parent link="l1362"/><child link="l1363"/></joint>
<link name="l1364"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1364" type="fixed"><parent link="l1363"/><child link="l1364"/></joint>
<link name="l1365"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1365" type="fixed"><parent link="l1364"/><child link="l1365"/></joint>
<link name="l1366"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1366" type="fixed"><parent link="l1365"/><child link="l1366"/></joint>
<link name="l1367"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1367" type="fixed"><parent link="l1366"/><child link="l1367"/></joint>
<link name="l1368"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1368" type="fixed"><parent link="l1367"/><child link="l1368"/></joint>
<link name="l1369"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1369" type="fixed"><parent link="l1368"/><child link="l1369"/></joint>
<link name="l1370"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1370" type="fixed"><parent link="l1369"/><child link="l1370"/></joint>
<link name="l1371"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1371" type="fixed"><parent link="l1370"/><child link="l1371"/></joint>
<link name="l1372"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1372" type="fixed"><parent link="l1371"/><child link="l1372"/></joint>
<link name="l1373"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1373" type="fixed"><parent link="l1372"/><child link="l1373"/></joint>
<link name="l1374"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1374" type="fixed"><parent link="l1373"/><child link="l1374"/></joint>
<link name="l1375"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1375" type="fixed"><parent link="l1374"/><child link="l1375"/></joint>
<link name="l1376"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1376" type="fixed"><parent link="l1375"/><child link="l1376"/></joint>
<link name="l1377"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1377" type="fixed"><parent link="l1376"/><child link="l1377"/></joint>
<link name="l1378"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1378" type="fixed"><parent link="l1377"/><child link="l1378"/></joint>
<link name="l1379"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1379" type="fixed"><parent link="l1378"/><child link="l1379"/></joint>
<link name="l1380"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1380" type="fixed"><parent link="l1379"/><child link="l1380"/></joint>
<link name="l1381"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1381" type="fixed"><parent link="l1380"/><child link="l1381"/></joint>
<link name="l1382"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1382" type="fixed"><parent link="l1381"/><child link="l1382"/></joint>
<link name="l1383"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1383" type="fixed"><parent link="l1382"/><child link="l1383"/></joint>
<link name="l1384"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1384" type="fixed"><parent link="l1383"/><child link="l1384"/></joint>
<link name="l1385"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1385" type="fixed"><parent link="l1384"/><child link="l1385"/></joint>
<link name="l1386"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1386" type="fixed"><parent link="l1385"/><child link="l1386"/></joint>
<link name="l1387"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1387" type="fixed"><parent link="l1386"/><child link="l1387"/></joint>
<link name="l1388"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1388" type="fixed"><parent link="l1387"/><child link="l1388"/></joint>
<link name="l1389"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1389" type="fixed"><parent link="l1388"/><child link="l1389"/></joint>
<link name="l1390"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1390" type="fixed"><parent link="l1389"/><child link="l1390"/></joint>
<link name="l1391"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1391" type="fixed"><parent link="l1390"/><child link="l1391"/></joint>
<link name="l1392"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1392" type="fixed"><parent link="l1391"/><child link="l1392"/></joint>
<link name="l1393"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1393" type="fixed"><parent link="l1392"/><child link="l1393"/></joint>
<link name="l1394"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1394" type="fixed"><parent link="l1393"/><child link="l1394"/></joint>
<link name="l1395"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1395" type="fixed"><parent link="l1394"/><child link="l1395"/></joint>
<link name="l1396"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1396" type="fixed"><parent link="l1395"/><child link="l1396"/></joint>
<link name="l1397"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1397" type="fixed"><parent link="l1396"/><child link="l1397"/></joint>
<link name="l1398"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1398" type="fixed"><parent link="l1397"/><child link="l1398"/></joint>
<link name="l1399"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1399" type="fixed"><parent link="l1398"/><child link="l1399"/></joint>
<link name="l1400"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1400" type="fixed"><parent link="l1399"/><child link="l1400"/></joint>
<link name="l1401"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1401" type="fixed"><parent link="l1400"/><child link="l1401"/></joint>
<link name="l1402"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1402" type="fixed"><parent link="l1401"/><child link="l1402"/></joint>
<link name="l1403"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1403" type="fixed"><parent link="l1402"/><child link="l1403"/></joint>
<link name="l1404"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1404" type="fixed"><parent link="l1403"/><child link="l1404"/></joint>
<link name="l1405"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1405" type="fixed"><parent link="l1404"/><child link="l1405"/></joint>
<link name="l1406"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1406" type="fixed"><parent link="l1405"/><child link="l1406"/></joint>
<link name="l1407"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1407" type="fixed"><parent link="l1406"/><child link="l1407"/></joint>
<link name="l1408"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1408" type="fixed"><parent link="l1407"/><child link="l1408"/></joint>
<link name="l1409"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1409" type="fixed"><parent link="l1408"/><child link="l1409"/></joint>
<link name="l1410"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1410" type="fixed"><parent link="l1409"/><child link="l1410"/></joint>
<link name="l1411"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1411" type="fixed"><parent link="l1410"/><child link="l1411"/></joint>
<link name="l1412"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1412" type="fixed"><parent link="l1411"/><child link="l1412"/></joint>
<link name="l1413"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1413" type="fixed"><parent link="l1412"/><child link="l1413"/></joint>
<link name="l1414"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1414" type="fixed"><parent link="l1413"/><child link="l1414"/></joint>
<link name="l1415"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1415" type="fixed"><parent link="l1414"/><child link="l1415"/></joint>
<link name="l1416"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1416" type="fixed"><parent link="l1415"/><child link="l1416"/></joint>
<link name="l1417"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1417" type="fixed"><parent link="l1416"/><child link="l1417"/></joint>
<link name="l1418"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1418" type="fixed"><parent link="l1417"/><child link="l1418"/></joint>
<link name="l1419"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1419" type="fixed"><parent link="l1418"/><child link="l1419"/></joint>
<link name="l1420"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1420" type="fixed"><parent link="l1419"/><child link="l1420"/></joint>
<link name="l1421"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1421" type="fixed"><parent link="l1420"/><child link="l1421"/></joint>
<link name="l1422"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1422" type="fixed"><parent link="l1421"/><child link="l1422"/></joint>
<link name="l1423"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1423" type="fixed"><parent link="l1422"/><child link="l1423"/></joint>
<link name="l1424"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1424" type="fixed"><parent link="l1423"/><child link="l1424"/></joint>
<link name="l1425"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1425" type="fixed"><parent link="l1424"/><child link="l1425"/></joint>
<link name="l1426"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1426" type="fixed"><parent link="l1425"/><child link="l1426"/></joint>
<link name="l1427"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1427" type="fixed"><parent link="l1426"/><child link="l1427"/></joint>
<link name="l1428"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1428" type="fixed"><parent link="l1427"/><child link="l1428"/></joint>
<link name="l1429"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1429" type="fixed"><parent link="l1428"/><child link="l1429"/></joint>
<link name="l1430"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1430" type="fixed"><parent link="l1429"/><child link="l1430"/></joint>
<link name="l1431"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1431" type="fixed"><parent link="l1430"/><child link="l1431"/></joint>
<link name="l1432"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1432" type="fixed"><parent link="l1431"/><child link="l1432"/></joint>
<link name="l1433"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1433" type="fixed"><parent link="l1432"/><child link="l1433"/></joint>
<link name="l1434"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1434" type="fixed"><parent link="l1433"/><child link="l1434"/></joint>
<link name="l1435"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1435" type="fixed"><parent link="l1434"/><child link="l1435"/></joint>
<link name="l1436"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1436" type="fixed"><parent link="l1435"/><child link="l1436"/></joint>
<link name="l1437"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1437" type="fixed"><parent link="l1436"/><child link="l1437"/></joint>
<link name="l1438"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1438" type="fixed"><parent link="l1437"/><child link="l1438"/></joint>
<link name="l1439"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1439" type="fixed"><parent link="l1438"/><child link="l1439"/></joint>
<link name="l1440"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1440" type="fixed"><parent link="l1439"/><child link="l1440"/></joint>
<link name="l1441"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1441" type="fixed"><parent link="l1440"/><child link="l1441"/></joint>
<link name="l1442"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1442" type="fixed"><parent link="l1441"/><child link="l1442"/></joint>
<link name="l1443"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1443" type="fixed"><parent link="l1442"/><child link="l1443"/></joint>
<link name="l1444"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1444" type="fixed"><parent link="l1443"/><child link="l1444"/></joint>
<link name="l1445"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1445" type="fixed"><parent link="l1444"/><child link="l1445"/></joint>
<link name="l1446"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1446" type="fixed"><parent link="l1445"/><child link="l1446"/></joint>
<link name="l1447"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1447" type="fixed"><parent link="l1446"/><child link="l1447"/></joint>
<link name="l1448"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1448" type="fixed"><parent link="l1447"/><child link="l1448"/></joint>
<link name="l1449"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1449" type="fixed"><parent link="l1448"/><child link="l1449"/></joint>
<link name="l1450"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1450" type="fixed"><parent link="l1449"/><child link="l1450"/></joint>
<link name="l1451"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1451" type="fixed"><parent link="l1450"/><child link="l1451"/></joint>
<link name="l1452"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1452" type="fixed"><parent link="l1451"/><child link="l1452"/></joint>
<link name="l1453"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1453" type="fixed"><parent link="l1452"/><child link="l1453"/></joint>
<link name="l1454"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1454" type="fixed"><parent link="l1453"/><child link="l1454"/></joint>
<link name="l1455"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1455" type="fixed"><parent link="l1454"/><child link="l1455"/></joint>
<link name="l1456"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1456" type="fixed"><parent link="l1455"/><child link="l1456"/></joint>
<link name="l1457"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1457" type="fixed"><parent link="l1456"/><child link="l1457"/></joint>
<link name="l1458"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1458" type="fixed"><parent link="l1457"/><child link="l1458"/></joint>
<link name="l1459"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1459" type="fixed"><parent link="l1458"/><child link="l1459"/></joint>
<link name="l1460"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1460" type="fixed"><parent link="l1459"/><child link="l1460"/></joint>
<link name="l1461"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1461" type="fixed"><parent link="l1460"/><child link="l1461"/></joint>
<link name="l1462"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1462" type="fixed"><parent link="l1461"/><child link="l1462"/></joint>
<link name="l1463"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1463" type="fixed"><parent link="l1462"/><child link="l1463"/></joint>
<link name="l1464"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1464" type="fixed"><parent link="l1463"/><child link="l1464"/></joint>
<link name="l1465"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1465" type="fixed"><parent link="l1464"/><child link="l1465"/></joint>
<link name="l1466"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1466" type="fixed"><parent link="l1465"/><child link="l1466"/></joint>
<link name="l1467"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1467" type="fixed"><parent link="l1466"/><child link="l1467"/></joint>
<link name="l1468"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1468" type="fixed"><parent link="l1467"/><child link="l1468"/></joint>
<link name="l1469"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1469" type="fixed"><parent link="l1468"/><child link="l1469"/></joint>
<link name="l1470"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1470" type="fixed"><parent link="l1469"/><child link="l1470"/></joint>
<link name="l1471"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1471" type="fixed"><parent link="l1470"/><child link="l1471"/></joint>
<link name="l1472"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1472" type="fixed"><parent link="l1471"/><child link="l1472"/></joint>
<link name="l1473"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1473" type="fixed"><parent link="l1472"/><child link="l1473"/></joint>
<link name="l1474"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1474" type="fixed"><parent link="l1473"/><child link="l1474"/></joint>
<link name="l1475"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1475" type="fixed"><parent link="l1474"/><child link="l1475"/></joint>
<link name="l1476"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1476" type="fixed"><parent link="l1475"/><child link="l1476"/></joint>
<link name="l1477"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1477" type="fixed"><parent link="l1476"/><child link="l1477"/></joint>
<link name="l1478"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1478" type="fixed"><parent link="l1477"/><child link="l1478"/></joint>
<link name="l1479"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1479" type="fixed"><parent link="l1478"/><child link="l1479"/></joint>
<link name="l1480"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1480" type="fixed"><parent link="l1479"/><child link="l1480"/></joint>
<link name="l1481"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1481" type="fixed"><parent link="l1480"/><child link="l1481"/></joint>
<link name="l1482"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1482" type="fixed"><parent link="l1481"/><child link="l1482"/></joint>
<link name="l1483"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1483" type="fixed"><parent link="l1482"/><child link="l1483"/></joint>
<link name="l1484"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1484" type="fixed"><parent link="l1483"/><child link="l1484"/></joint>
<link name="l1485"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1485" type="fixed"><parent link="l1484"/><child link="l1485"/></joint>
<link name="l1486"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1486" type="fixed"><parent link="l1485"/><child link="l1486"/></joint>
<link name="l1487"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1487" type="fixed"><parent link="l1486"/><child link="l1487"/></joint>
<link name="l1488"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1488" type="fixed"><parent link="l1487"/><child link="l1488"/></joint>
<link name="l1489"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1489" type="fixed"><parent link="l1488"/><child link="l1489"/></joint>
<link name="l1490"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1490" type="fixed"><parent link="l1489"/><child link="l1490"/></joint>
<link name="l1491"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1491" type="fixed"><parent link="l1490"/><child link="l1491"/></joint>
<link name="l1492"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1492" type="fixed"><parent link="l1491"/><child link="l1492"/></joint>
<link name="l1493"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1493" type="fixed"><parent link="l1492"/><child link="l1493"/></joint>
<link name="l1494"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1494" type="fixed"><parent link="l1493"/><child link="l1494"/></joint>
<link name="l1495"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1495" type="fixed"><parent link="l1494"/><child link="l1495"/></joint>
<link name="l1496"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1496" type="fixed"><parent link="l1495"/><child link="l1496"/></joint>
<link name="l1497"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1497" type="fixed"><parent link="l1496"/><child link="l1497"/></joint>
<link name="l1498"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1498" type="fixed"><parent link="l1497"/><child link="l1498"/></joint>
<link name="l1499"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1499" type="fixed"><parent link="l1498"/><child link="l1499"/></joint>
<link name="l1500"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1500" type="fixed"><parent link="l1499"/><child link="l1500"/></joint>
<link name="l1501"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1501" type="fixed"><parent link="l1500"/><child link="l1501"/></joint>
<link name="l1502"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1502" type="fixed"><parent link="l1501"/><child link="l1502"/></joint>
<link name="l1503"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1503" type="fixed"><parent link="l1502"/><child link="l1503"/></joint>
<link name="l1504"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1504" type="fixed"><parent link="l1503"/><child link="l1504"/></joint>
<link name="l1505"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1505" type="fixed"><parent link="l1504"/><child link="l1505"/></joint>
<link name="l1506"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1506" type="fixed"><parent link="l1505"/><child link="l1506"/></joint>
<link name="l1507"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1507" type="fixed"><parent link="l1506"/><child link="l1507"/></joint>
<link name="l1508"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1508" type="fixed"><parent link="l1507"/><child link="l1508"/></joint>
<link name="l1509"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1509" type="fixed"><parent link="l1508"/><child link="l1509"/></joint>
<link name="l1510"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1510" type="fixed"><parent link="l1509"/><child link="l1510"/></joint>
<link name="l1511"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1511" type="fixed"><parent link="l1510"/><child link="l1511"/></joint>
<link name="l1512"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1512" type="fixed"><parent link="l1511"/><child link="l1512"/></joint>
<link name="l1513"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1513" type="fixed"><parent link="l1512"/><child link="l1513"/></joint>
<link name="l1514"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1514" type="fixed"><parent link="l1513"/><child link="l1514"/></joint>
<link name="l1515"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1515" type="fixed"><parent link="l1514"/><child link="l1515"/></joint>
<link name="l1516"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1516" type="fixed"><parent link="l1515"/><child link="l1516"/></joint>
<link name="l1517"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1517" type="fixed"><parent link="l1516"/><child link="l1517"/></joint>
<link name="l1518"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1518" type="fixed"><parent link="l1517"/><child link="l1518"/></joint>
<link name="l1519"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1519" type="fixed"><parent link="l1518"/><child link="l1519"/></joint>
<link name="l1520"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1520" type="fixed"><parent link="l1519"/><child link="l1520"/></joint>
<link name="l1521"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1521" type="fixed"><parent link="l1520"/><child link="l1521"/></joint>
<link name="l1522"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1522" type="fixed"><parent link="l1521"/><child link="l1522"/></joint>
<link name="l1523"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1523" type="fixed"><parent link="l1522"/><child link="l1523"/></joint>
<link name="l1524"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1524" type="fixed"><parent link="l1523"/><child link="l1524"/></joint>
<link name="l1525"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1525" type="fixed"><parent link="l1524"/><child link="l1525"/></joint>
<link name="l1526"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1526" type="fixed"><parent link="l1525"/><child link="l1526"/></joint>
<link name="l1527"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1527" type="fixed"><parent link="l1526"/><child link="l1527"/></joint>
<link name="l1528"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1528" type="fixed"><parent link="l1527"/><child link="l1528"/></joint>
<link name="l1529"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1529" type="fixed"><parent link="l1528"/><child link="l1529"/></joint>
<link name="l1530"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1530" type="fixed"><parent link="l1529"/><child link="l1530"/></joint>
<link name="l1531"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1531" type="fixed"><parent link="l1530"/><child link="l1531"/></joint>
<link name="l1532"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1532" type="fixed"><parent link="l1531"/><child link="l1532"/></joint>
<link name="l1533"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1533" type="fixed"><parent link="l1532"/><child link="l1533"/></joint>
<link name="l1534"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1534" type="fixed"><parent link="l1533"/><child link="l1534"/></joint>
<link name="l1535"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1535" type="fixed"><parent link="l1534"/><child link="l1535"/></joint>
<link name="l1536"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1536" type="fixed"><parent link="l1535"/><child link="l1536"/></joint>
<link name="l1537"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1537" type="fixed"><parent link="l1536"/><child link="l1537"/></joint>
<link name="l1538"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1538" type="fixed"><parent link="l1537"/><child link="l1538"/></joint>
<link name="l1539"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1539" type="fixed"><parent link="l1538"/><child link="l1539"/></joint>
<link name="l1540"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1540" type="fixed"><parent link="l1539"/><child link="l1540"/></joint>
<link name="l1541"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1541" type="fixed"><parent link="l1540"/><child link="l1541"/></joint>
<link name="l1542"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1542" type="fixed"><parent link="l1541"/><child link="l1542"/></joint>
<link name="l1543"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1543" type="fixed"><parent link="l1542"/><child link="l1543"/></joint>
<link name="l1544"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1544" type="fixed"><parent link="l1543"/><child link="l1544"/></joint>
<link name="l1545"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1545" type="fixed"><parent link="l1544"/><child link="l1545"/></joint>
<link name="l1546"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1546" type="fixed"><parent link="l1545"/><child link="l1546"/></joint>
<link name="l1547"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1547" type="fixed"><parent link="l1546"/><child link="l1547"/></joint>
<link name="l1548"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1548" type="fixed"><parent link="l1547"/><child link="l1548"/></joint>
<link name="l1549"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1549" type="fixed"><parent link="l1548"/><child link="l1549"/></joint>
<link name="l1550"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1550" type="fixed"><parent link="l1549"/><child link="l1550"/></joint>
<link name="l1551"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1551" type="fixed"><parent link="l1550"/><child link="l1551"/></joint>
<link name="l1552"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1552" type="fixed"><parent link="l1551"/><child link="l1552"/></joint>
<link name="l1553"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1553" type="fixed"><parent link="l1552"/><child link="l1553"/></joint>
<link name="l1554"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1554" type="fixed"><parent link="l1553"/><child link="l1554"/></joint>
<link name="l1555"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1555" type="fixed"><parent link="l1554"/><child link="l1555"/></joint>
<link name="l1556"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1556" type="fixed"><parent link="l1555"/><child link="l1556"/></joint>
<link name="l1557"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1557" type="fixed"><parent link="l1556"/><child link="l1557"/></joint>
<link name="l1558"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1558" type="fixed"><parent link="l1557"/><child link="l1558"/></joint>
<link name="l1559"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1559" type="fixed"><parent link="l1558"/><child link="l1559"/></joint>
<link name="l1560"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1560" type="fixed"><parent link="l1559"/><child link="l1560"/></joint>
<link name="l1561"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1561" type="fixed"><parent link="l1560"/><child link="l1561"/></joint>
<link name="l1562"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1562" type="fixed"><parent link="l1561"/><child link="l1562"/></joint>
<link name="l1563"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1563" type="fixed"><parent link="l1562"/><child link="l1563"/></joint>
<link name="l1564"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1564" type="fixed"><parent link="l1563"/><child link="l1564"/></joint>
<link name="l1565"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1565" type="fixed"><parent link="l1564"/><child link="l1565"/></joint>
<link name="l1566"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1566" type="fixed"><parent link="l1565"/><child link="l1566"/></joint>
<link name="l1567"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1567" type="fixed"><parent link="l1566"/><child link="l1567"/></joint>
<link name="l1568"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1568" type="fixed"><parent link="l1567"/><child link="l1568"/></joint>
<link name="l1569"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1569" type="fixed"><parent link="l1568"/><child link="l1569"/></joint>
<link name="l1570"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1570" type="fixed"><parent link="l1569"/><child link="l1570"/></joint>
<link name="l1571"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1571" type="fixed"><parent link="l1570"/><child link="l1571"/></joint>
<link name="l1572"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1572" type="fixed"><parent link="l1571"/><child link="l1572"/></joint>
<link name="l1573"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1573" type="fixed"><parent link="l1572"/><child link="l1573"/></joint>
<link name="l1574"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1574" type="fixed"><parent link="l1573"/><child link="l1574"/></joint>
<link name="l1575"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1575" type="fixed"><parent link="l1574"/><child link="l1575"/></joint>
<link name="l1576"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1576" type="fixed"><parent link="l1575"/><child link="l1576"/></joint>
<link name="l1577"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1577" type="fixed"><parent link="l1576"/><child link="l1577"/></joint>
<link name="l1578"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1578" type="fixed"><parent link="l1577"/><child link="l1578"/></joint>
<link name="l1579"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1579" type="fixed"><parent link="l1578"/><child link="l1579"/></joint>
<link name="l1580"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1580" type="fixed"><parent link="l1579"/><child link="l1580"/></joint>
<link name="l1581"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1581" type="fixed"><parent link="l1580"/><child link="l1581"/></joint>
<link name="l1582"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1582" type="fixed"><parent link="l1581"/><child link="l1582"/></joint>
<link name="l1583"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1583" type="fixed"><parent link="l1582"/><child link="l1583"/></joint>
<link name="l1584"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1584" type="fixed"><parent link="l1583"/><child link="l1584"/></joint>
<link name="l1585"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1585" type="fixed"><parent link="l1584"/><child link="l1585"/></joint>
<link name="l1586"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1586" type="fixed"><parent link="l1585"/><child link="l1586"/></joint>
<link name="l1587"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1587" type="fixed"><parent link="l1586"/><child link="l1587"/></joint>
<link name="l1588"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1588" type="fixed"><parent link="l1587"/><child link="l1588"/></joint>
<link name="l1589"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1589" type="fixed"><parent link="l1588"/><child link="l1589"/></joint>
<link name="l1590"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1590" type="fixed"><parent link="l1589"/><child link="l1590"/></joint>
<link name="l1591"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1591" type="fixed"><parent link="l1590"/><child link="l1591"/></joint>
<link name="l1592"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1592" type="fixed"><parent link="l1591"/><child link="l1592"/></joint>
<link name="l1593"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1593" type="fixed"><parent link="l1592"/><child link="l1593"/></joint>
<link name="l1594"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1594" type="fixed"><parent link="l1593"/><child link="l1594"/></joint>
<link name="l1595"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1595" type="fixed"><parent link="l1594"/><child link="l1595"/></joint>
<link name="l1596"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1596" type="fixed"><parent link="l1595"/><child link="l1596"/></joint>
<link name="l1597"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1597" type="fixed"><parent link="l1596"/><child link="l1597"/></joint>
<link name="l1598"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1598" type="fixed"><parent link="l1597"/><child link="l1598"/></joint>
<link name="l1599"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1599" type="fixed"><parent link="l1598"/><child link="l1599"/></joint>
<link name="l1600"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1600" type="fixed"><parent link="l1599"/><child link="l1600"/></joint>
<link name="l1601"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1601" type="fixed"><parent link="l1600"/><child link="l1601"/></joint>
<link name="l1602"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1602" type="fixed"><parent link="l1601"/><child link="l1602"/></joint>
<link name="l1603"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1603" type="fixed"><parent link="l1602"/><child link="l1603"/></joint>
<link name="l1604"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1604" type="fixed"><parent link="l1603"/><child link="l1604"/></joint>
<link name="l1605"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1605" type="fixed"><parent link="l1604"/><child link="l1605"/></joint>
<link name="l1606"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1606" type="fixed"><parent link="l1605"/><child link="l1606"/></joint>
<link name="l1607"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1607" type="fixed"><parent link="l1606"/><child link="l1607"/></joint>
<link name="l1608"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1608" type="fixed"><parent link="l1607"/><child link="l1608"/></joint>
<link name="l1609"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1609" type="fixed"><parent link="l1608"/><child link="l1609"/></joint>
<link name="l1610"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1610" type="fixed"><parent link="l1609"/><child link="l1610"/></joint>
<link name="l1611"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1611" type="fixed"><parent link="l1610"/><child link="l1611"/></joint>
<link name="l1612"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1612" type="fixed"><parent link="l1611"/><child link="l1612"/></joint>
<link name="l1613"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1613" type="fixed"><parent link="l1612"/><child link="l1613"/></joint>
<link name="l1614"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1614" type="fixed"><parent link="l1613"/><child link="l1614"/></joint>
<link name="l1615"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1615" type="fixed"><parent link="l1614"/><child link="l1615"/></joint>
<link name="l1616"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1616" type="fixed"><parent link="l1615"/><child link="l1616"/></joint>
<link name="l1617"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1617" type="fixed"><parent link="l1616"/><child link="l1617"/></joint>
<link name="l1618"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1618" type="fixed"><parent link="l1617"/><child link="l1618"/></joint>
<link name="l1619"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1619" type="fixed"><parent link="l1618"/><child link="l1619"/></joint>
<link name="l1620"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1620" type="fixed"><parent link="l1619"/><child link="l1620"/></joint>
<link name="l1621"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1621" type="fixed"><parent link="l1620"/><child link="l1621"/></joint>
<link name="l1622"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1622" type="fixed"><parent link="l1621"/><child link="l1622"/></joint>
<link name="l1623"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1623" type="fixed"><parent link="l1622"/><child link="l1623"/></joint>
<link name="l1624"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1624" type="fixed"><parent link="l1623"/><child link="l1624"/></joint>
<link name="l1625"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1625" type="fixed"><parent link="l1624"/><child link="l1625"/></joint>
<link name="l1626"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1626" type="fixed"><parent link="l1625"/><child link="l1626"/></joint>
<link name="l1627"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1627" type="fixed"><parent link="l1626"/><child link="l1627"/></joint>
<link name="l1628"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1628" type="fixed"><parent link="l1627"/><child link="l1628"/></joint>
<link name="l1629"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1629" type="fixed"><parent link="l1628"/><child link="l1629"/></joint>
<link name="l1630"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1630" type="fixed"><parent link="l1629"/><child link="l1630"/></joint>
<link name="l1631"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1631" type="fixed"><parent link="l1630"/><child link="l1631"/></joint>
<link name="l1632"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1632" type="fixed"><parent link="l1631"/><child link="l1632"/></joint>
<link name="l1633"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1633" type="fixed"><parent link="l1632"/><child link="l1633"/></joint>
<link name="l1634"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1634" type="fixed"><parent link="l1633"/><child link="l1634"/></joint>
<link name="l1635"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1635" type="fixed"><parent link="l1634"/><child link="l1635"/></joint>
<link name="l1636"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1636" type="fixed"><parent link="l1635"/><child link="l1636"/></joint>
<link name="l1637"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1637" type="fixed"><parent link="l1636"/><child link="l1637"/></joint>
<link name="l1638"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1638" type="fixed"><parent link="l1637"/><child link="l1638"/></joint>
<link name="l1639"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1639" type="fixed"><parent link="l1638"/><child link="l1639"/></joint>
<link name="l1640"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1640" type="fixed"><parent link="l1639"/><child link="l1640"/></joint>
<link name="l1641"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1641" type="fixed"><parent link="l1640"/><child link="l1641"/></joint>
<link name="l1642"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1642" type="fixed"><parent link="l1641"/><child link="l1642"/></joint>
<link name="l1643"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1643" type="fixed"><parent link="l1642"/><child link="l1643"/></joint>
<link name="l1644"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1644" type="fixed"><parent link="l1643"/><child link="l1644"/></joint>
<link name="l1645"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1645" type="fixed"><parent link="l1644"/><child link="l1645"/></joint>
<link name="l1646"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1646" type="fixed"><parent link="l1645"/><child link="l1646"/></joint>
<link name="l1647"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1647" type="fixed"><parent link="l1646"/><child link="l1647"/></joint>
<link name="l1648"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1648" type="fixed"><parent link="l1647"/><child link="l1648"/></joint>
<link name="l1649"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1649" type="fixed"><parent link="l1648"/><child link="l1649"/></joint>
<link name="l1650"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1650" type="fixed"><parent link="l1649"/><child link="l1650"/></joint>
<link name="l1651"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1651" type="fixed"><parent link="l1650"/><child link="l1651"/></joint>
<link name="l1652"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1652" type="fixed"><parent link="l1651"/><child link="l1652"/></joint>
<link name="l1653"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1653" type="fixed"><parent link="l1652"/><child link="l1653"/></joint>
<link name="l1654"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1654" type="fixed"><parent link="l1653"/><child link="l1654"/></joint>
<link name="l1655"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1655" type="fixed"><parent link="l1654"/><child link="l1655"/></joint>
<link name="l1656"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1656" type="fixed"><parent link="l1655"/><child link="l1656"/></joint>
<link name="l1657"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1657" type="fixed"><parent link="l1656"/><child link="l1657"/></joint>
<link name="l1658"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1658" type="fixed"><parent link="l1657"/><child link="l1658"/></joint>
<link name="l1659"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1659" type="fixed"><parent link="l1658"/><child link="l1659"/></joint>
<link name="l1660"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1660" type="fixed"><parent link="l1659"/><child link="l1660"/></joint>
<link name="l1661"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1661" type="fixed"><parent link="l1660"/><child link="l1661"/></joint>
<link name="l1662"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1662" type="fixed"><parent link="l1661"/><child link="l1662"/></joint>
<link name="l1663"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1663" type="fixed"><parent link="l1662"/><child link="l1663"/></joint>
<link name="l1664"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1664" type="fixed"><parent link="l1663"/><child link="l1664"/></joint>
<link name="l1665"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1665" type="fixed"><parent link="l1664"/><child link="l1665"/></joint>
<link name="l1666"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1666" type="fixed"><parent link="l1665"/><child link="l1666"/></joint>
<link name="l1667"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1667" type="fixed"><parent link="l1666"/><child link="l1667"/></joint>
<link name="l1668"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1668" type="fixed"><parent link="l1667"/><child link="l1668"/></joint>
<link name="l1669"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1669" type="fixed"><parent link="l1668"/><child link="l1669"/></joint>
<link name="l1670"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1670" type="fixed"><parent link="l1669"/><child link="l1670"/></joint>
<link name="l1671"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1671" type="fixed"><parent link="l1670"/><child link="l1671"/></joint>
<link name="l1672"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1672" type="fixed"><parent link="l1671"/><child link="l1672"/></joint>
<link name="l1673"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1673" type="fixed"><parent link="l1672"/><child link="l1673"/></joint>
<link name="l1674"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1674" type="fixed"><parent link="l1673"/><child link="l1674"/></joint>
<link name="l1675"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1675" type="fixed"><parent link="l1674"/><child link="l1675"/></joint>
<link name="l1676"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1676" type="fixed"><parent link="l1675"/><child link="l1676"/></joint>
<link name="l1677"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1677" type="fixed"><parent link="l1676"/><child link="l1677"/></joint>
<link name="l1678"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1678" type="fixed"><parent link="l1677"/><child link="l1678"/></joint>
<link name="l1679"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1679" type="fixed"><parent link="l1678"/><child link="l1679"/></joint>
<link name="l1680"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1680" type="fixed"><parent link="l1679"/><child link="l1680"/></joint>
<link name="l1681"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1681" type="fixed"><parent link="l1680"/><child link="l1681"/></joint>
<link name="l1682"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1682" type="fixed"><parent link="l1681"/><child link="l1682"/></joint>
<link name="l1683"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1683" type="fixed"><parent link="l1682"/><child link="l1683"/></joint>
<link name="l1684"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1684" type="fixed"><parent link="l1683"/><child link="l1684"/></joint>
<link name="l1685"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1685" type="fixed"><parent link="l1684"/><child link="l1685"/></joint>
<link name="l1686"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1686" type="fixed"><parent link="l1685"/><child link="l1686"/></joint>
<link name="l1687"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1687" type="fixed"><parent link="l1686"/><child link="l1687"/></joint>
<link name="l1688"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1688" type="fixed"><parent link="l1687"/><child link="l1688"/></joint>
<link name="l1689"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1689" type="fixed"><parent link="l1688"/><child link="l1689"/></joint>
<link name="l1690"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1690" type="fixed"><parent link="l1689"/><child link="l1690"/></joint>
<link name="l1691"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1691" type="fixed"><parent link="l1690"/><child link="l1691"/></joint>
<link name="l1692"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1692" type="fixed"><parent link="l1691"/><child link="l1692"/></joint>
<link name="l1693"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1693" type="fixed"><parent link="l1692"/><child link="l1693"/></joint>
<link name="l1694"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1694" type="fixed"><parent link="l1693"/><child link="l1694"/></joint>
<link name="l1695"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1695" type="fixed"><parent link="l1694"/><child link="l1695"/></joint>
<link name="l1696"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1696" type="fixed"><parent link="l1695"/><child link="l1696"/></joint>
<link name="l1697"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1697" type="fixed"><parent link="l1696"/><child link="l1697"/></joint>
<link name="l1698"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1698" type="fixed"><parent link="l1697"/><child link="l1698"/></joint>
<link name="l1699"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1699" type="fixed"><parent link="l1698"/><child link="l1699"/></joint>
<link name="l1700"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1700" type="fixed"><parent link="l1699"/><child link="l1700"/></joint>
<link name="l1701"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1701" type="fixed"><parent link="l1700"/><child link="l1701"/></joint>
<link name="l1702"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1702" type="fixed"><parent link="l1701"/><child link="l1702"/></joint>
<link name="l1703"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1703" type="fixed"><parent link="l1702"/><child link="l1703"/></joint>
<link name="l1704"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1704" type="fixed"><parent link="l1703"/><child link="l1704"/></joint>
<link name="l1705"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1705" type="fixed"><parent link="l1704"/><child link="l1705"/></joint>
<link name="l1706"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1706" type="fixed"><parent link="l1705"/><child link="l1706"/></joint>
<link name="l1707"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1707" type="fixed"><parent link="l1706"/><child link="l1707"/></joint>
<link name="l1708"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1708" type="fixed"><parent link="l1707"/><child link="l1708"/></joint>
<link name="l1709"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1709" type="fixed"><parent link="l1708"/><child link="l1709"/></joint>
<link name="l1710"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1710" type="fixed"><parent link="l1709"/><child link="l1710"/></joint>
<link name="l1711"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1711" type="fixed"><parent link="l1710"/><child link="l1711"/></joint>
<link name="l1712"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1712" type="fixed"><parent link="l1711"/><child link="l1712"/></joint>
<link name="l1713"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1713" type="fixed"><parent link="l1712"/><child link="l1713"/></joint>
<link name="l1714"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1714" type="fixed"><parent link="l1713"/><child link="l1714"/></joint>
<link name="l1715"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1715" type="fixed"><parent link="l1714"/><child link="l1715"/></joint>
<link name="l1716"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1716" type="fixed"><parent link="l1715"/><child link="l1716"/></joint>
<link name="l1717"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1717" type="fixed"><parent link="l1716"/><child link="l1717"/></joint>
<link name="l1718"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1718" type="fixed"><parent link="l1717"/><child link="l1718"/></joint>
<link name="l1719"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1719" type="fixed"><parent link="l1718"/><child link="l1719"/></joint>
<link name="l1720"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1720" type="fixed"><parent link="l1719"/><child link="l1720"/></joint>
<link name="l1721"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1721" type="fixed"><parent link="l1720"/><child link="l1721"/></joint>
<link name="l1722"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1722" type="fixed"><parent link="l1721"/><child link="l1722"/></joint>
<link name="l1723"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1723" type="fixed"><parent link="l1722"/><child link="l1723"/></joint>
<link name="l1724"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1724" type="fixed"><parent link="l1723"/><child link="l1724"/></joint>
<link name="l1725"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1725" type="fixed"><parent link="l1724"/><child link="l1725"/></joint>
<link name="l1726"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1726" type="fixed"><parent link="l1725"/><child link="l1726"/></joint>
<link name="l1727"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1727" type="fixed"><parent link="l1726"/><child link="l1727"/></joint>
<link name="l1728"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1728" type="fixed"><parent link="l1727"/><child link="l1728"/></joint>
<link name="l1729"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1729" type="fixed"><parent link="l1728"/><child link="l1729"/></joint>
<link name="l1730"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1730" type="fixed"><parent link="l1729"/><child link="l1730"/></joint>
<link name="l1731"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1731" type="fixed"><parent link="l1730"/><child link="l1731"/></joint>
<link name="l1732"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1732" type="fixed"><parent link="l1731"/><child link="l1732"/></joint>
<link name="l1733"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1733" type="fixed"><parent link="l1732"/><child link="l1733"/></joint>
<link name="l1734"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1734" type="fixed"><parent link="l1733"/><child link="l1734"/></joint>
<link name="l1735"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1735" type="fixed"><parent link="l1734"/><child link="l1735"/></joint>
<link name="l1736"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1736" type="fixed"><parent link="l1735"/><child link="l1736"/></joint>
<link name="l1737"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1737" type="fixed"><parent link="l1736"/><child link="l1737"/></joint>
<link name="l1738"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1738" type="fixed"><parent link="l1737"/><child link="l1738"/></joint>
<link name="l1739"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1739" type="fixed"><parent link="l1738"/><child link="l1739"/></joint>
<link name="l1740"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1740" type="fixed"><parent link="l1739"/><child link="l1740"/></joint>
<link name="l1741"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1741" type="fixed"><parent link="l1740"/><child link="l1741"/></joint>
<link name="l1742"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1742" type="fixed"><parent link="l1741"/><child link="l1742"/></joint>
<link name="l1743"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1743" type="fixed"><parent link="l1742"/><child link="l1743"/></joint>
<link name="l1744"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1744" type="fixed"><parent link="l1743"/><child link="l1744"/></joint>
<link name="l1745"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1745" type="fixed"><parent link="l1744"/><child link="l1745"/></joint>
<link name="l1746"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1746" type="fixed"><parent link="l1745"/><child link="l1746"/></joint>
<link name="l1747"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1747" type="fixed"><parent link="l1746"/><child link="l1747"/></joint>
<link name="l1748"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1748" type="fixed"><parent link="l1747"/><child link="l1748"/></joint>
<link name="l1749"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1749" type="fixed"><parent link="l1748"/><child link="l1749"/></joint>
<link name="l1750"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1750" type="fixed"><parent link="l1749"/><child link="l1750"/></joint>
<link name="l1751"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1751" type="fixed"><parent link="l1750"/><child link="l1751"/></joint>
<link name="l1752"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1752" type="fixed"><parent link="l1751"/><child link="l1752"/></joint>
<link name="l1753"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1753" type="fixed"><parent link="l1752"/><child link="l1753"/></joint>
<link name="l1754"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1754" type="fixed"><parent link="l1753"/><child link="l1754"/></joint>
<link name="l1755"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1755" type="fixed"><parent link="l1754"/><child link="l1755"/></joint>
<link name="l1756"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1756" type="fixed"><parent link="l1755"/><child link="l1756"/></joint>
<link name="l1757"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1757" type="fixed"><parent link="l1756"/><child link="l1757"/></joint>
<link name="l1758"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1758" type="fixed"><parent link="l1757"/><child link="l1758"/></joint>
<link name="l1759"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1759" type="fixed"><parent link="l1758"/><child link="l1759"/></joint>
<link name="l1760"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1760" type="fixed"><parent link="l1759"/><child link="l1760"/></joint>
<link name="l1761"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1761" type="fixed"><parent link="l1760"/><child link="l1761"/></joint>
<link name="l1762"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1762" type="fixed"><parent link="l1761"/><child link="l1762"/></joint>
<link name="l1763"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1763" type="fixed"><parent link="l1762"/><child link="l1763"/></joint>
<link name="l1764"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1764" type="fixed"><parent link="l1763"/><child link="l1764"/></joint>
<link name="l1765"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1765" type="fixed"><parent link="l1764"/><child link="l1765"/></joint>
<link name="l1766"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1766" type="fixed"><parent link="l1765"/><child link="l1766"/></joint>
<link name="l1767"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1767" type="fixed"><parent link="l1766"/><child link="l1767"/></joint>
<link name="l1768"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1768" type="fixed"><parent link="l1767"/><child link="l1768"/></joint>
<link name="l1769"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1769" type="fixed"><parent link="l1768"/><child link="l1769"/></joint>
<link name="l1770"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1770" type="fixed"><parent link="l1769"/><child link="l1770"/></joint>
<link name="l1771"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1771" type="fixed"><parent link="l1770"/><child link="l1771"/></joint>
<link name="l1772"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1772" type="fixed"><parent link="l1771"/><child link="l1772"/></joint>
<link name="l1773"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1773" type="fixed"><parent link="l1772"/><child link="l1773"/></joint>
<link name="l1774"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1774" type="fixed"><parent link="l1773"/><child link="l1774"/></joint>
<link name="l1775"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1775" type="fixed"><parent link="l1774"/><child link="l1775"/></joint>
<link name="l1776"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1776" type="fixed"><parent link="l1775"/><child link="l1776"/></joint>
<link name="l1777"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1777" type="fixed"><parent link="l1776"/><child link="l1777"/></joint>
<link name="l1778"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1778" type="fixed"><parent link="l1777"/><child link="l1778"/></joint>
<link name="l1779"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1779" type="fixed"><parent link="l1778"/><child link="l1779"/></joint>
<link name="l1780"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1780" type="fixed"><parent link="l1779"/><child link="l1780"/></joint>
<link name="l1781"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1781" type="fixed"><parent link="l1780"/><child link="l1781"/></joint>
<link name="l1782"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1782" type="fixed"><parent link="l1781"/><child link="l1782"/></joint>
<link name="l1783"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1783" type="fixed"><parent link="l1782"/><child link="l1783"/></joint>
<link name="l1784"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1784" type="fixed"><parent link="l1783"/><child link="l1784"/></joint>
<link name="l1785"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1785" type="fixed"><parent link="l1784"/><child link="l1785"/></joint>
<link name="l1786"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1786" type="fixed"><parent link="l1785"/><child link="l1786"/></joint>
<link name="l1787"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1787" type="fixed"><parent link="l1786"/><child link="l1787"/></joint>
<link name="l1788"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1788" type="fixed"><parent link="l1787"/><child link="l1788"/></joint>
<link name="l1789"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1789" type="fixed"><parent link="l1788"/><child link="l1789"/></joint>
<link name="l1790"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1790" type="fixed"><parent link="l1789"/><child link="l1790"/></joint>
<link name="l1791"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1791" type="fixed"><parent link="l1790"/><child link="l1791"/></joint>
<link name="l1792"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1792" type="fixed"><parent link="l1791"/><child link="l1792"/></joint>
<link name="l1793"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1793" type="fixed"><parent link="l1792"/><child link="l1793"/></joint>
<link name="l1794"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1794" type="fixed"><parent link="l1793"/><child link="l1794"/></joint>
<link name="l1795"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1795" type="fixed"><parent link="l1794"/><child link="l1795"/></joint>
<link name="l1796"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1796" type="fixed"><parent link="l1795"/><child link="l1796"/></joint>
<link name="l1797"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1797" type="fixed"><parent link="l1796"/><child link="l1797"/></joint>
<link name="l1798"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1798" type="fixed"><parent link="l1797"/><child link="l1798"/></joint>
<link name="l1799"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1799" type="fixed"><parent link="l1798"/><child link="l1799"/></joint>
<link name="l1800"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1800" type="fixed"><parent link="l1799"/><child link="l1800"/></joint>
<link name="l1801"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1801" type="fixed"><parent link="l1800"/><child link="l1801"/></joint>
<link name="l1802"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1802" type="fixed"><parent link="l1801"/><child link="l1802"/></joint>
<link name="l1803"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1803" type="fixed"><parent link="l1802"/><child link="l1803"/></joint>
<link name="l1804"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1804" type="fixed"><parent link="l1803"/><child link="l1804"/></joint>
<link name="l1805"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1805" type="fixed"><parent link="l1804"/><child link="l1805"/></joint>
<link name="l1806"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1806" type="fixed"><parent link="l1805"/><child link="l1806"/></joint>
<link name="l1807"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1807" type="fixed"><parent link="l1806"/><child link="l1807"/></joint>
<link name="l1808"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1808" type="fixed"><parent link="l1807"/><child link="l1808"/></joint>
<link name="l1809"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1809" type="fixed"><parent link="l1808"/><child link="l1809"/></joint>
<link name="l1810"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1810" type="fixed"><parent link="l1809"/><child link="l1810"/></joint>
<link name="l1811"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1811" type="fixed"><parent link="l1810"/><child link="l1811"/></joint>
<link name="l1812"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1812" type="fixed"><parent link="l1811"/><child link="l1812"/></joint>
<link name="l1813"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1813" type="fixed"><parent link="l1812"/><child link="l1813"/></joint>
<link name="l1814"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1814" type="fixed"><parent link="l1813"/><child link="l1814"/></joint>
<link name="l1815"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1815" type="fixed"><parent link="l1814"/><child link="l1815"/></joint>
<link name="l1816"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1816" type="fixed"><parent link="l1815"/><child link="l1816"/></joint>
<link name="l1817"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1817" type="fixed"><parent link="l1816"/><child link="l1817"/></joint>
<link name="l1818"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1818" type="fixed"><parent link="l1817"/><child link="l1818"/></joint>
<link name="l1819"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1819" type="fixed"><parent link="l1818"/><child link="l1819"/></joint>
<link name="l1820"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1820" type="fixed"><parent link="l1819"/><child link="l1820"/></joint>
<link name="l1821"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1821" type="fixed"><parent link="l1820"/><child link="l1821"/></joint>
<link name="l1822"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1822" type="fixed"><parent link="l1821"/><child link="l1822"/></joint>
<link name="l1823"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1823" type="fixed"><parent link="l1822"/><child link="l1823"/></joint>
<link name="l1824"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1824" type="fixed"><parent link="l1823"/><child link="l1824"/></joint>
<link name="l1825"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1825" type="fixed"><parent link="l1824"/><child link="l1825"/></joint>
<link name="l1826"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1826" type="fixed"><parent link="l1825"/><child link="l1826"/></joint>
<link name="l1827"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1827" type="fixed"><parent link="l1826"/><child link="l1827"/></joint>
<link name="l1828"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1828" type="fixed"><parent link="l1827"/><child link="l1828"/></joint>
<link name="l1829"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1829" type="fixed"><parent link="l1828"/><child link="l1829"/></joint>
<link name="l1830"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1830" type="fixed"><parent link="l1829"/><child link="l1830"/></joint>
<link name="l1831"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1831" type="fixed"><parent link="l1830"/><child link="l1831"/></joint>
<link name="l1832"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1832" type="fixed"><parent link="l1831"/><child link="l1832"/></joint>
<link name="l1833"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1833" type="fixed"><parent link="l1832"/><child link="l1833"/></joint>
<link name="l1834"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1834" type="fixed"><parent link="l1833"/><child link="l1834"/></joint>
<link name="l1835"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1835" type="fixed"><parent link="l1834"/><child link="l1835"/></joint>
<link name="l1836"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1836" type="fixed"><parent link="l1835"/><child link="l1836"/></joint>
<link name="l1837"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1837" type="fixed"><parent link="l1836"/><child link="l1837"/></joint>
<link name="l1838"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1838" type="fixed"><parent link="l1837"/><child link="l1838"/></joint>
<link name="l1839"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1839" type="fixed"><parent link="l1838"/><child link="l1839"/></joint>
<link name="l1840"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1840" type="fixed"><parent link="l1839"/><child link="l1840"/></joint>
<link name="l1841"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1841" type="fixed"><parent link="l1840"/><child link="l1841"/></joint>
<link name="l1842"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1842" type="fixed"><parent link="l1841"/><child link="l1842"/></joint>
<link name="l1843"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1843" type="fixed"><parent link="l1842"/><child link="l1843"/></joint>
<link name="l1844"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1844" type="fixed"><parent link="l1843"/><child link="l1844"/></joint>
<link name="l1845"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1845" type="fixed"><parent link="l1844"/><child link="l1845"/></joint>
<link name="l1846"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1846" type="fixed"><parent link="l1845"/><child link="l1846"/></joint>
<link name="l1847"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1847" type="fixed"><parent link="l1846"/><child link="l1847"/></joint>
<link name="l1848"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1848" type="fixed"><parent link="l1847"/><child link="l1848"/></joint>
<link name="l1849"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1849" type="fixed"><parent link="l1848"/><child link="l1849"/></joint>
<link name="l1850"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1850" type="fixed"><parent link="l1849"/><child link="l1850"/></joint>
<link name="l1851"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1851" type="fixed"><parent link="l1850"/><child link="l1851"/></joint>
<link name="l1852"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1852" type="fixed"><parent link="l1851"/><child link="l1852"/></joint>
<link name="l1853"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1853" type="fixed"><parent link="l1852"/><child link="l1853"/></joint>
<link name="l1854"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1854" type="fixed"><parent link="l1853"/><child link="l1854"/></joint>
<link name="l1855"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1855" type="fixed"><parent link="l1854"/><child link="l1855"/></joint>
<link name="l1856"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1856" type="fixed"><parent link="l1855"/><child link="l1856"/></joint>
<link name="l1857"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1857" type="fixed"><parent link="l1856"/><child link="l1857"/></joint>
<link name="l1858"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1858" type="fixed"><parent link="l1857"/><child link="l1858"/></joint>
<link name="l1859"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1859" type="fixed"><parent link="l1858"/><child link="l1859"/></joint>
<link name="l1860"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1860" type="fixed"><parent link="l1859"/><child link="l1860"/></joint>
<link name="l1861"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1861" type="fixed"><parent link="l1860"/><child link="l1861"/></joint>
<link name="l1862"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1862" type="fixed"><parent link="l1861"/><child link="l1862"/></joint>
<link name="l1863"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1863" type="fixed"><parent link="l1862"/><child link="l1863"/></joint>
<link name="l1864"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1864" type="fixed"><parent link="l1863"/><child link="l1864"/></joint>
<link name="l1865"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1865" type="fixed"><parent link="l1864"/><child link="l1865"/></joint>
<link name="l1866"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1866" type="fixed"><parent link="l1865"/><child link="l1866"/></joint>
<link name="l1867"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1867" type="fixed"><parent link="l1866"/><child link="l1867"/></joint>
<link name="l1868"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1868" type="fixed"><parent link="l1867"/><child link="l1868"/></joint>
<link name="l1869"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1869" type="fixed"><parent link="l1868"/><child link="l1869"/></joint>
<link name="l1870"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1870" type="fixed"><parent link="l1869"/><child link="l1870"/></joint>
<link name="l1871"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1871" type="fixed"><parent link="l1870"/><child link="l1871"/></joint>
<link name="l1872"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1872" type="fixed"><parent link="l1871"/><child link="l1872"/></joint>
<link name="l1873"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1873" type="fixed"><parent link="l1872"/><child link="l1873"/></joint>
<link name="l1874"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1874" type="fixed"><parent link="l1873"/><child link="l1874"/></joint>
<link name="l1875"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1875" type="fixed"><parent link="l1874"/><child link="l1875"/></joint>
<link name="l1876"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1876" type="fixed"><parent link="l1875"/><child link="l1876"/></joint>
<link name="l1877"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1877" type="fixed"><parent link="l1876"/><child link="l1877"/></joint>
<link name="l1878"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1878" type="fixed"><parent link="l1877"/><child link="l1878"/></joint>
<link name="l1879"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1879" type="fixed"><parent link="l1878"/><child link="l1879"/></joint>
<link name="l1880"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1880" type="fixed"><parent link="l1879"/><child link="l1880"/></joint>
<link name="l1881"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1881" type="fixed"><parent link="l1880"/><child link="l1881"/></joint>
<link name="l1882"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1882" type="fixed"><parent link="l1881"/><child link="l1882"/></joint>
<link name="l1883"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1883" type="fixed"><parent link="l1882"/><child link="l1883"/></joint>
<link name="l1884"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1884" type="fixed"><parent link="l1883"/><child link="l1884"/></joint>
<link name="l1885"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1885" type="fixed"><parent link="l1884"/><child link="l1885"/></joint>
<link name="l1886"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1886" type="fixed"><parent link="l1885"/><child link="l1886"/></joint>
<link name="l1887"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1887" type="fixed"><parent link="l1886"/><child link="l1887"/></joint>
<link name="l1888"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1888" type="fixed"><parent link="l1887"/><child link="l1888"/></joint>
<link name="l1889"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1889" type="fixed"><parent link="l1888"/><child link="l1889"/></joint>
<link name="l1890"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1890" type="fixed"><parent link="l1889"/><child link="l1890"/></joint>
<link name="l1891"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1891" type="fixed"><parent link="l1890"/><child link="l1891"/></joint>
<link name="l1892"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1892" type="fixed"><parent link="l1891"/><child link="l1892"/></joint>
<link name="l1893"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1893" type="fixed"><parent link="l1892"/><child link="l1893"/></joint>
<link name="l1894"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1894" type="fixed"><parent link="l1893"/><child link="l1894"/></joint>
<link name="l1895"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1895" type="fixed"><parent link="l1894"/><child link="l1895"/></joint>
<link name="l1896"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1896" type="fixed"><parent link="l1895"/><child link="l1896"/></joint>
<link name="l1897"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1897" type="fixed"><parent link="l1896"/><child link="l1897"/></joint>
<link name="l1898"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1898" type="fixed"><parent link="l1897"/><child link="l1898"/></joint>
<link name="l1899"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1899" type="fixed"><parent link="l1898"/><child link="l1899"/></joint>
<link name="l1900"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1900" type="fixed"><parent link="l1899"/><child link="l1900"/></joint>
<link name="l1901"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1901" type="fixed"><parent link="l1900"/><child link="l1901"/></joint>
<link name="l1902"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1902" type="fixed"><parent link="l1901"/><child link="l1902"/></joint>
<link name="l1903"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1903" type="fixed"><parent link="l1902"/><child link="l1903"/></joint>
<link name="l1904"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1904" type="fixed"><parent link="l1903"/><child link="l1904"/></joint>
<link name="l1905"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1905" type="fixed"><parent link="l1904"/><child link="l1905"/></joint>
<link name="l1906"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1906" type="fixed"><parent link="l1905"/><child link="l1906"/></joint>
<link name="l1907"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1907" type="fixed"><parent link="l1906"/><child link="l1907"/></joint>
<link name="l1908"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1908" type="fixed"><parent link="l1907"/><child link="l1908"/></joint>
<link name="l1909"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1909" type="fixed"><parent link="l1908"/><child link="l1909"/></joint>
<link name="l1910"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1910" type="fixed"><parent link="l1909"/><child link="l1910"/></joint>
<link name="l1911"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1911" type="fixed"><parent link="l1910"/><child link="l1911"/></joint>
<link name="l1912"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1912" type="fixed"><parent link="l1911"/><child link="l1912"/></joint>
<link name="l1913"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1913" type="fixed"><parent link="l1912"/><child link="l1913"/></joint>
<link name="l1914"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1914" type="fixed"><parent link="l1913"/><child link="l1914"/></joint>
<link name="l1915"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1915" type="fixed"><parent link="l1914"/><child link="l1915"/></joint>
<link name="l1916"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1916" type="fixed"><parent link="l1915"/><child link="l1916"/></joint>
<link name="l1917"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1917" type="fixed"><parent link="l1916"/><child link="l1917"/></joint>
<link name="l1918"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1918" type="fixed"><parent link="l1917"/><child link="l1918"/></joint>
<link name="l1919"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1919" type="fixed"><parent link="l1918"/><child link="l1919"/></joint>
<link name="l1920"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1920" type="fixed"><parent link="l1919"/><child link="l1920"/></joint>
<link name="l1921"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1921" type="fixed"><parent link="l1920"/><child link="l1921"/></joint>
<link name="l1922"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1922" type="fixed"><parent link="l1921"/><child link="l1922"/></joint>
<link name="l1923"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1923" type="fixed"><parent link="l1922"/><child link="l1923"/></joint>
<link name="l1924"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1924" type="fixed"><parent link="l1923"/><child link="l1924"/></joint>
<link name="l1925"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1925" type="fixed"><parent link="l1924"/><child link="l1925"/></joint>
<link name="l1926"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1926" type="fixed"><parent link="l1925"/><child link="l1926"/></joint>
<link name="l1927"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1927" type="fixed"><parent link="l1926"/><child link="l1927"/></joint>
<link name="l1928"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1928" type="fixed"><parent link="l1927"/><child link="l1928"/></joint>
<link name="l1929"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1929" type="fixed"><parent link="l1928"/><child link="l1929"/></joint>
<link name="l1930"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1930" type="fixed"><parent link="l1929"/><child link="l1930"/></joint>
<link name="l1931"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1931" type="fixed"><parent link="l1930"/><child link="l1931"/></joint>
<link name="l1932"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1932" type="fixed"><parent link="l1931"/><child link="l1932"/></joint>
<link name="l1933"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1933" type="fixed"><parent link="l1932"/><child link="l1933"/></joint>
<link name="l1934"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1934" type="fixed"><parent link="l1933"/><child link="l1934"/></joint>
<link name="l1935"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1935" type="fixed"><parent link="l1934"/><child link="l1935"/></joint>
<link name="l1936"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1936" type="fixed"><parent link="l1935"/><child link="l1936"/></joint>
<link name="l1937"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1937" type="fixed"><parent link="l1936"/><child link="l1937"/></joint>
<link name="l1938"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1938" type="fixed"><parent link="l1937"/><child link="l1938"/></joint>
<link name="l1939"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1939" type="fixed"><parent link="l1938"/><child link="l1939"/></joint>
<link name="l1940"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1940" type="fixed"><parent link="l1939"/><child link="l1940"/></joint>
<link name="l1941"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1941" type="fixed"><parent link="l1940"/><child link="l1941"/></joint>
<link name="l1942"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1942" type="fixed"><parent link="l1941"/><child link="l1942"/></joint>
<link name="l1943"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1943" type="fixed"><parent link="l1942"/><child link="l1943"/></joint>
<link name="l1944"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1944" type="fixed"><parent link="l1943"/><child link="l1944"/></joint>
<link name="l1945"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1945" type="fixed"><parent link="l1944"/><child link="l1945"/></joint>
<link name="l1946"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1946" type="fixed"><parent link="l1945"/><child link="l1946"/></joint>
<link name="l1947"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1947" type="fixed"><parent link="l1946"/><child link="l1947"/></joint>
<link name="l1948"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1948" type="fixed"><parent link="l1947"/><child link="l1948"/></joint>
<link name="l1949"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1949" type="fixed"><parent link="l1948"/><child link="l1949"/></joint>
<link name="l1950"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1950" type="fixed"><parent link="l1949"/><child link="l1950"/></joint>
<link name="l1951"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1951" type="fixed"><parent link="l1950"/><child link="l1951"/></joint>
<link name="l1952"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1952" type="fixed"><parent link="l1951"/><child link="l1952"/></joint>
<link name="l1953"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1953" type="fixed"><parent link="l1952"/><child link="l1953"/></joint>
<link name="l1954"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1954" type="fixed"><parent link="l1953"/><child link="l1954"/></joint>
<link name="l1955"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1955" type="fixed"><parent link="l1954"/><child link="l1955"/></joint>
<link name="l1956"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1956" type="fixed"><parent link="l1955"/><child link="l1956"/></joint>
<link name="l1957"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1957" type="fixed"><parent link="l1956"/><child link="l1957"/></joint>
<link name="l1958"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1958" type="fixed"><parent link="l1957"/><child link="l1958"/></joint>
<link name="l1959"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1959" type="fixed"><parent link="l1958"/><child link="l1959"/></joint>
<link name="l1960"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1960" type="fixed"><parent link="l1959"/><child link="l1960"/></joint>
<link name="l1961"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1961" type="fixed"><parent link="l1960"/><child link="l1961"/></joint>
<link name="l1962"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1962" type="fixed"><parent link="l1961"/><child link="l1962"/></joint>
<link name="l1963"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1963" type="fixed"><parent link="l1962"/><child link="l1963"/></joint>
<link name="l1964"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1964" type="fixed"><parent link="l1963"/><child link="l1964"/></joint>
<link name="l1965"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1965" type="fixed"><parent link="l1964"/><child link="l1965"/></joint>
<link name="l1966"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1966" type="fixed"><parent link="l1965"/><child link="l1966"/></joint>
<link name="l1967"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1967" type="fixed"><parent link="l1966"/><child link="l1967"/></joint>
<link name="l1968"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1968" type="fixed"><parent link="l1967"/><child link="l1968"/></joint>
<link name="l1969"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1969" type="fixed"><parent link="l1968"/><child link="l1969"/></joint>
<link name="l1970"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1970" type="fixed"><parent link="l1969"/><child link="l1970"/></joint>
<link name="l1971"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1971" type="fixed"><parent link="l1970"/><child link="l1971"/></joint>
<link name="l1972"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1972" type="fixed"><parent link="l1971"/><child link="l1972"/></joint>
<link name="l1973"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1973" type="fixed"><parent link="l1972"/><child link="l1973"/></joint>
<link name="l1974"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1974" type="fixed"><parent link="l1973"/><child link="l1974"/></joint>
<link name="l1975"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1975" type="fixed"><parent link="l1974"/><child link="l1975"/></joint>
<link name="l1976"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1976" type="fixed"><parent link="l1975"/><child link="l1976"/></joint>
<link name="l1977"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1977" type="fixed"><parent link="l1976"/><child link="l1977"/></joint>
<link name="l1978"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1978" type="fixed"><parent link="l1977"/><child link="l1978"/></joint>
<link name="l1979"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1979" type="fixed"><parent link="l1978"/><child link="l1979"/></joint>
<link name="l1980"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1980" type="fixed"><parent link="l1979"/><child link="l1980"/></joint>
<link name="l1981"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1981" type="fixed"><parent link="l1980"/><child link="l1981"/></joint>
<link name="l1982"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1982" type="fixed"><parent link="l1981"/><child link="l1982"/></joint>
<link name="l1983"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1983" type="fixed"><parent link="l1982"/><child link="l1983"/></joint>
<link name="l1984"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1984" type="fixed"><parent link="l1983"/><child link="l1984"/></joint>
<link name="l1985"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1985" type="fixed"><parent link="l1984"/><child link="l1985"/></joint>
<link name="l1986"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1986" type="fixed"><parent link="l1985"/><child link="l1986"/></joint>
<link name="l1987"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1987" type="fixed"><parent link="l1986"/><child link="l1987"/></joint>
<link name="l1988"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1988" type="fixed"><parent link="l1987"/><child link="l1988"/></joint>
<link name="l1989"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1989" type="fixed"><parent link="l1988"/><child link="l1989"/></joint>
<link name="l1990"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1990" type="fixed"><parent link="l1989"/><child link="l1990"/></joint>
<link name="l1991"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1991" type="fixed"><parent link="l1990"/><child link="l1991"/></joint>
<link name="l1992"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1992" type="fixed"><parent link="l1991"/><child link="l1992"/></joint>
<link name="l1993"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1993" type="fixed"><parent link="l1992"/><child link="l1993"/></joint>
<link name="l1994"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1994" type="fixed"><parent link="l1993"/><child link="l1994"/></joint>
<link name="l1995"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1995" type="fixed"><parent link="l1994"/><child link="l1995"/></joint>
<link name="l1996"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1996" type="fixed"><parent link="l1995"/><child link="l1996"/></joint>
<link name="l1997"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1997" type="fixed"><parent link="l1996"/><child link="l1997"/></joint>
<link name="l1998"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1998" type="fixed"><parent link="l1997"/><child link="l1998"/></joint>
<link name="l1999"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="j1999" type="fixed"><parent link="l1998"/><child link="l1999"/></joint>
</robot>
