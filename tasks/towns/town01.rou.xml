<?xml version="1.0" encoding="UTF-8"?>
<!-- town01: vehicle types and background routes (tasks/towns/build_towns.py) -->
<routes>
    <vType id="background" sigma="0.5" speedDev="0.1" length="4.5" minGap="2.5"/>
    <vType id="ego" sigma="0" speedDev="0" length="4.5" minGap="2.5" color="1,0,0"/>
    <route id="bg0" edges="E4E3 E3D3 D3D2 D2D1 D1D0 D0E0 E0E1"/>
    <route id="bg1" edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3D3"/>
    <route id="bg2" edges="C3B3 B3B2 B2B1 B1C1 C1C2"/>
    <route id="bg3" edges="B2B1 B1A1 A1A2 A2A3 A3B3 B3B4 B4A4 A4A3"/>
    <route id="bg4" edges="F3F4 F4E4 E4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0E1"/>
    <route id="bg5" edges="A2B2 B2C2 C2D2 D2E2"/>
    <route id="bg6" edges="C2C3 C3D3 D3E3 E3E2"/>
    <route id="bg7" edges="E4E3 E3D3 D3C3 C3C2 C2C1 C1C0"/>
    <route id="bg8" edges="B4A4 A4A3 A3A2 A2A1 A1B1 B1B0 B0C0"/>
    <route id="bg9" edges="C1C0 C0B0 B0B1 B1A1 A1A2 A2B2 B2B1"/>
    <route id="bg10" edges="B2B3 B3B4 B4C4 C4D4 D4E4 E4E3"/>
    <route id="bg11" edges="D3C3 C3C2 C2D2 D2E2 E2E1"/>
    <route id="bg12" edges="C4D4 D4D3 D3E3 E3E4 E4D4"/>
    <route id="bg13" edges="B1B0 B0C0 C0D0 D0E0 E0F0"/>
    <route id="bg14" edges="A1B1 B1B0 B0C0 C0D0 D0E0 E0F0 F0F1"/>
    <route id="bg15" edges="C4C3 C3B3 B3A3"/>
    <route id="bg16" edges="D3E3 E3E2 E2E1 E1F1 F1F0"/>
    <route id="bg17" edges="C3D3 D3D2 D2C2 C2B2 B2B1 B1B0 B0C0"/>
    <route id="bg18" edges="E4E3 E3D3 D3C3 C3C2 C2B2 B2B3 B3C3"/>
    <route id="bg19" edges="C3C4 C4D4 D4D3 D3E3 E3F3 F3F2"/>
    <route id="bg20" edges="D4C4 C4C3 C3C2 C2C1 C1C0 C0D0"/>
    <route id="bg21" edges="D0E0 E0E1 E1D1 D1D2 D2D3 D3C3 C3C2"/>
    <route id="bg22" edges="F3E3 E3D3 D3D2 D2E2 E2E3"/>
    <route id="bg23" edges="D4D3 D3C3 C3C4 C4B4"/>
    <route id="bg24" edges="C1B1 B1B2 B2C2 C2C1"/>
    <route id="bg25" edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F2"/>
    <route id="bg26" edges="A3B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0F0 F0F1"/>
    <route id="bg27" edges="C4B4 B4A4 A4A3 A3B3 B3B4"/>
    <route id="bg28" edges="B3A3 A3A2 A2A1 A1B1 B1B0 B0C0 C0D0 D0E0 E0F0"/>
    <route id="bg29" edges="F2E2 E2D2 D2C2 C2C1"/>
    <route id="bg30" edges="D0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4E3"/>
    <route id="bg31" edges="B0B1 B1B2 B2C2 C2C1 C1B1"/>
    <route id="bg32" edges="B3B2 B2A2 A2A1 A1A0"/>
    <route id="bg33" edges="B2B1 B1C1 C1C2 C2C3 C3D3 D3E3 E3F3 F3F4 F4E4"/>
    <route id="bg34" edges="D0C0 C0B0 B0B1 B1C1"/>
    <route id="bg35" edges="B0C0 C0C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4B4"/>
    <route id="bg36" edges="E1E0 E0D0 D0D1 D1D2 D2D3 D3E3 E3E2"/>
    <route id="bg37" edges="F4E4 E4D4 D4C4 C4C3"/>
    <route id="bg38" edges="F0E0 E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4C4"/>
    <route id="bg39" edges="B3B4 B4C4 C4C3 C3C2 C2D2 D2E2 E2E3"/>
    <route id="bg40" edges="E1E2 E2D2 D2D1 D1E1 E1E0"/>
    <route id="bg41" edges="E1E0 E0D0 D0D1 D1D2 D2E2 E2F2 F2F1"/>
    <route id="bg42" edges="B3C3 C3D3 D3E3 E3E4"/>
    <route id="bg43" edges="C1C0 C0B0 B0B1 B1A1 A1A2 A2A3 A3B3 B3B2"/>
    <route id="bg44" edges="C0D0 D0D1 D1D2 D2E2 E2E1"/>
    <route id="bg45" edges="B0C0 C0C1 C1D1 D1E1 E1F1"/>
    <route id="bg46" edges="E4E3 E3E2 E2E1 E1F1 F1F0"/>
    <route id="bg47" edges="A4B4 B4B3 B3B2 B2B1 B1A1 A1A2"/>
    <route id="bg48" edges="E1E0 E0D0 D0D1 D1D2 D2E2 E2E3 E3D3"/>
    <route id="bg49" edges="D1E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    <route id="bg50" edges="D0D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4"/>
    <route id="bg51" edges="D4C4 C4C3 C3D3 D3D4 D4E4"/>
    <route id="bg52" edges="F3F4 F4E4 E4E3 E3D3"/>
    <route id="bg53" edges="C0C1 C1C2 C2B2 B2B1"/>
    <route id="bg54" edges="E0D0 D0D1 D1E1 E1F1 F1F2 F2E2"/>
    <route id="bg55" edges="D3E3 E3E2 E2D2 D2D3 D3D4 D4E4"/>
    <route id="bg56" edges="A2B2 B2B1 B1A1 A1A2 A2A3 A3B3"/>
    <route id="bg57" edges="D4C4 C4C3 C3C2 C2C1 C1D1"/>
    <route id="bg58" edges="E2E3 E3D3 D3C3 C3C4 C4D4"/>
    <route id="bg59" edges="F0E0 E0D0 D0D1 D1D2 D2C2 C2C1"/>
    <route id="bg60" edges="F3F4 F4E4 E4D4 D4D3 D3D2 D2D1 D1C1"/>
    <route id="bg61" edges="E2F2 F2F3 F3E3 E3D3 D3C3 C3C2 C2C1"/>
    <route id="bg62" edges="D1D0 D0C0 C0C1 C1C2 C2D2 D2E2 E2E1"/>
    <route id="bg63" edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3B4 B4C4"/>
    <route id="bg64" edges="F3F4 F4E4 E4D4 D4C4 C4C3 C3B3 B3B4"/>
    <route id="bg65" edges="A1A2 A2A3 A3A4 A4B4"/>
    <route id="bg66" edges="F2F3 F3E3 E3E2 E2E1 E1E0 E0D0"/>
    <route id="bg67" edges="C0C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    <route id="bg68" edges="B2C2 C2C1 C1D1 D1E1 E1F1 F1F0 F0E0"/>
    <route id="bg69" edges="C0B0 B0B1 B1A1 A1A2 A2A3 A3B3"/>
    <route id="bg70" edges="E1E0 E0D0 D0C0 C0B0 B0B1 B1A1 A1A0 A0B0"/>
    <route id="bg71" edges="F1F2 F2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0A0 A0A1"/>
    <route id="bg72" edges="D2E2 E2E1 E1D1 D1C1 C1B1 B1B2 B2A2"/>
    <route id="bg73" edges="C1B1 B1B2 B2B3 B3C3"/>
    <route id="bg74" edges="F2E2 E2E3 E3F3 F3F2"/>
    <route id="bg75" edges="F4E4 E4D4 D4C4 C4B4 B4B3 B3A3 A3A2 A2B2"/>
    <route id="bg76" edges="E2D2 D2D1 D1E1 E1F1 F1F0 F0E0"/>
    <route id="bg77" edges="A2A1 A1B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4 E4F4"/>
    <route id="bg78" edges="D4E4 E4E3 E3D3 D3C3 C3B3 B3B4 B4A4 A4A3"/>
    <route id="bg79" edges="E2F2 F2F1 F1E1 E1D1 D1C1 C1B1 B1B0 B0A0"/>
    <route id="bg80" edges="E3E2 E2D2 D2C2 C2C3 C3D3 D3D2"/>
    <route id="bg81" edges="D1D0 D0C0 C0C1 C1B1 B1B0 B0C0"/>
    <route id="bg82" edges="A0A1 A1B1 B1C1 C1C0"/>
    <route id="bg83" edges="A2B2 B2B1 B1C1 C1D1 D1E1 E1F1"/>
    <route id="bg84" edges="E0F0 F0F1 F1E1 E1E2 E2E3 E3E4 E4D4 D4D3"/>
    <route id="bg85" edges="C0B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2F2 F2F1"/>
    <route id="bg86" edges="C1C2 C2D2 D2D1 D1D0 D0E0 E0F0 F0F1"/>
    <route id="bg87" edges="A4B4 B4B3 B3A3 A3A2 A2A1 A1A0 A0B0"/>
    <route id="bg88" edges="C1B1 B1B2 B2C2 C2D2 D2E2"/>
    <route id="bg89" edges="D2E2 E2E1 E1D1 D1D0 D0E0 E0E1"/>
    <route id="bg90" edges="C4C3 C3D3 D3D2"/>
    <route id="bg91" edges="B3C3 C3C4 C4D4 D4E4 E4E3"/>
    <route id="bg92" edges="D1D2 D2C2 C2B2"/>
    <route id="bg93" edges="C2C1 C1D1 D1E1 E1E2 E2D2"/>
    <route id="bg94" edges="B2B3 B3C3 C3C2 C2D2 D2E2 E2E3"/>
    <route id="bg95" edges="B2C2 C2C1 C1D1 D1E1 E1F1"/>
    <route id="bg96" edges="C4C3 C3B3 B3B2 B2B1 B1C1 C1C2"/>
    <route id="bg97" edges="D1D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4B4"/>
    <route id="bg98" edges="B2C2 C2C1 C1B1 B1A1 A1A0 A0B0"/>
    <route id="bg99" edges="C1D1 D1D0 D0C0 C0B0 B0B1 B1B2 B2C2"/>
    <route id="bg100" edges="C1C0 C0D0 D0D1 D1D2 D2D3 D3E3 E3F3"/>
    <route id="bg101" edges="D3D2 D2C2 C2C3 C3D3"/>
    <route id="bg102" edges="E3F3 F3F2 F2E2 E2E1 E1D1 D1D2"/>
    <route id="bg103" edges="C4B4 B4B3 B3C3 C3D3 D3E3 E3F3 F3F2"/>
    <route id="bg104" edges="B3A3 A3A2 A2B2 B2C2 C2D2"/>
    <route id="bg105" edges="F1F2 F2E2 E2D2 D2D1 D1D0"/>
    <route id="bg106" edges="B4B3 B3B2 B2B1 B1C1 C1C2"/>
    <route id="bg107" edges="C4B4 B4B3 B3A3 A3A2 A2A1 A1A0"/>
    <route id="bg108" edges="C4B4 B4B3 B3C3 C3C4 C4D4 D4E4 E4E3"/>
    <route id="bg109" edges="C4B4 B4B3 B3B2 B2C2 C2D2 D2E2 E2F2"/>
    <route id="bg110" edges="A2A1 A1B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3E2"/>
    <route id="bg111" edges="A3A2 A2B2 B2C2 C2C3 C3B3 B3B2"/>
    <route id="bg112" edges="D1C1 C1C0 C0D0 D0D1 D1E1 E1F1 F1F2 F2E2"/>
    <route id="bg113" edges="F2F1 F1E1 E1D1 D1C1 C1B1 B1A1"/>
    <route id="bg114" edges="D0D1 D1C1 C1B1 B1B0 B0C0 C0C1"/>
    <route id="bg115" edges="D0C0 C0B0 B0B1 B1A1 A1A2 A2A3 A3B3"/>
    <route id="bg116" edges="B2A2 A2A3 A3B3 B3B4 B4A4"/>
    <route id="bg117" edges="D1C1 C1C2 C2C3 C3D3 D3D4"/>
    <route id="bg118" edges="C3C2 C2D2 D2D3"/>
    <route id="bg119" edges="B2B1 B1C1 C1D1 D1D2"/>
    <route id="bg120" edges="B0C0 C0C1 C1B1 B1B2 B2C2 C2C1"/>
    <route id="bg121" edges="D3D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0C1"/>
    <route id="bg122" edges="B3B4 B4C4 C4D4 D4E4 E4E3 E3D3"/>
    <route id="bg123" edges="F0F1 F1E1 E1D1 D1C1 C1C2 C2C3 C3D3"/>
    <route id="bg124" edges="D4C4 C4C3 C3D3 D3D4"/>
    <route id="bg125" edges="C2C1 C1C0 C0D0 D0D1"/>
    <route id="bg126" edges="A1A2 A2B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1F0 F0E0"/>
    <route id="bg127" edges="A1A0 A0B0 B0B1 B1A1 A1A2 A2B2"/>
    <route id="bg128" edges="F2F3 F3E3 E3D3 D3C3 C3C2 C2D2"/>
    <route id="bg129" edges="B4C4 C4C3 C3C2 C2C1"/>
    <route id="bg130" edges="E2E1 E1D1 D1C1 C1C2 C2D2"/>
    <route id="bg131" edges="E4E3 E3D3 D3C3 C3B3 B3B2 B2B1 B1A1 A1A2"/>
    <route id="bg132" edges="B4B3 B3B2 B2B1 B1B0"/>
    <route id="bg133" edges="A3A4 A4B4 B4B3 B3C3 C3D3 D3E3 E3F3 F3F4"/>
    <route id="bg134" edges="C4C3 C3B3 B3B2 B2B1 B1B0 B0A0"/>
    <route id="bg135" edges="E1D1 D1D2 D2E2"/>
    <route id="bg136" edges="F2F1 F1E1 E1E2 E2E3 E3E4 E4F4"/>
    <route id="bg137" edges="A4B4 B4C4 C4D4 D4D3"/>
    <route id="bg138" edges="E2D2 D2D1 D1E1 E1F1 F1F2"/>
    <route id="bg139" edges="D3E3 E3E2 E2D2 D2C2 C2C3 C3B3"/>
    <route id="bg140" edges="E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4"/>
    <route id="bg141" edges="A4A3 A3B3 B3C3 C3C4 C4B4 B4B3"/>
    <route id="bg142" edges="E0F0 F0F1 F1F2 F2E2 E2E1 E1F1"/>
    <route id="bg143" edges="E1D1 D1D0 D0E0 E0E1 E1E2"/>
    <route id="bg144" edges="A0A1 A1A2 A2A3 A3B3 B3B4 B4C4 C4D4"/>
    <route id="bg145" edges="B2B3 B3C3 C3D3 D3E3 E3F3 F3F2 F2E2"/>
    <route id="bg146" edges="A1B1 B1B0 B0C0 C0D0 D0E0 E0E1 E1D1"/>
    <route id="bg147" edges="C0D0 D0D1 D1D2 D2D3"/>
    <route id="bg148" edges="E1E0 E0D0 D0D1 D1E1 E1E2 E2D2"/>
    <route id="bg149" edges="A2A1 A1B1 B1B2 B2B3 B3C3 C3D3 D3D4"/>
    <route id="bg150" edges="E0E1 E1D1 D1C1 C1B1"/>
    <route id="bg151" edges="B3B2 B2C2 C2C3 C3C4 C4D4 D4E4 E4E3"/>
    <route id="bg152" edges="C1D1 D1D0 D0C0 C0B0 B0B1 B1A1 A1A2"/>
    <route id="bg153" edges="C0C1 C1C2 C2D2 D2D3 D3C3"/>
    <route id="bg154" edges="C0D0 D0D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4B4"/>
    <route id="bg155" edges="B3B2 B2B1 B1A1"/>
    <route id="bg156" edges="F1F2 F2E2 E2E1 E1F1 F1F0"/>
    <route id="bg157" edges="A4A3 A3A2 A2A1 A1A0 A0B0"/>
    <route id="bg158" edges="E2F2 F2F1 F1E1 E1D1 D1D2"/>
    <route id="bg159" edges="B2C2 C2C3 C3B3 B3A3"/>
    <route id="bg160" edges="C0C1 C1D1 D1D0 D0E0"/>
    <route id="bg161" edges="C1C2 C2D2 D2D1 D1E1 E1E0 E0D0"/>
    <route id="bg162" edges="D3C3 C3B3 B3B2 B2B1 B1A1 A1A2"/>
    <route id="bg163" edges="B1A1 A1A2 A2A3 A3B3 B3B4 B4A4"/>
    <route id="bg164" edges="A3A2 A2A1 A1B1 B1B0"/>
    <route id="bg165" edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2E1"/>
    <route id="bg166" edges="D1D2 D2C2 C2B2 B2B1 B1A1"/>
    <route id="bg167" edges="A0A1 A1A2 A2B2 B2C2 C2D2 D2E2"/>
    <route id="bg168" edges="B2C2 C2C3 C3C4 C4D4 D4E4"/>
    <route id="bg169" edges="B0B1 B1B2 B2C2 C2D2 D2E2 E2E3 E3D3"/>
    <route id="bg170" edges="E2E3 E3D3 D3D2 D2D1"/>
    <route id="bg171" edges="F2E2 E2D2 D2C2 C2B2 B2B3 B3A3"/>
    <route id="bg172" edges="E4E3 E3D3 D3D2 D2D1 D1E1"/>
    <route id="bg173" edges="A3B3 B3B2 B2C2 C2C3 C3B3"/>
    <route id="bg174" edges="D2D1 D1C1 C1B1 B1A1 A1A2 A2A3"/>
    <route id="bg175" edges="E2F2 F2F1 F1E1 E1D1 D1C1 C1B1"/>
    <route id="bg176" edges="B1C1 C1C2 C2B2 B2A2 A2A3"/>
    <route id="bg177" edges="C2B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1F2 F2E2"/>
    <route id="bg178" edges="A2A3 A3B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0F0"/>
    <route id="bg179" edges="B1B2 B2C2 C2C1 C1D1 D1E1 E1E0 E0D0"/>
    <route id="bg180" edges="D2D3 D3E3 E3E2 E2E1 E1E0"/>
    <route id="bg181" edges="D4C4 C4B4 B4B3 B3C3"/>
    <route id="bg182" edges="D0E0 E0E1 E1D1 D1D2 D2C2"/>
    <route id="bg183" edges="D3D4 D4C4 C4C3 C3D3 D3E3"/>
    <route id="bg184" edges="C0B0 B0B1 B1A1 A1A0 A0B0 B0C0"/>
    <route id="bg185" edges="C0C1 C1D1 D1D0 D0C0 C0B0"/>
    <route id="bg186" edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3E3"/>
    <route id="bg187" edges="C0B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2F2 F2F3 F3E3"/>
    <route id="bg188" edges="F3F4 F4E4 E4E3 E3E2 E2F2 F2F1 F1E1"/>
    <route id="bg189" edges="F4E4 E4D4 D4D3 D3D2 D2D1 D1C1"/>
    <route id="bg190" edges="E3F3 F3F4 F4E4 E4E3"/>
    <route id="bg191" edges="F1E1 E1D1 D1C1 C1C2 C2C3 C3C4 C4D4"/>
    <route id="bg192" edges="C4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1F0"/>
    <route id="bg193" edges="C2D2 D2D1 D1D0"/>
    <route id="bg194" edges="D0D1 D1C1 C1C0"/>
    <route id="bg195" edges="B0C0 C0C1 C1D1 D1E1 E1E2"/>
    <route id="bg196" edges="B0C0 C0C1 C1C2 C2D2 D2D1"/>
    <route id="bg197" edges="B3B2 B2B1 B1B0 B0C0 C0C1"/>
    <route id="bg198" edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3F3"/>
    <route id="bg199" edges="E1E2 E2D2 D2C2 C2B2 B2B3 B3A3"/>
    <route id="bg200" edges="B0B1 B1C1 C1D1 D1E1 E1F1 F1F2 F2E2"/>
    <route id="bg201" edges="E2E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4"/>
    <route id="bg202" edges="E0E1 E1D1 D1D0 D0C0 C0C1"/>
    <route id="bg203" edges="B4B3 B3C3 C3D3 D3E3 E3E4 E4D4"/>
    <route id="bg204" edges="B2B3 B3C3 C3C2 C2D2 D2E2 E2E1 E1D1"/>
    <route id="bg205" edges="C1C0 C0D0 D0D1 D1D2 D2C2"/>
    <route id="bg206" edges="F2F1 F1E1 E1D1 D1D2 D2D3 D3D4 D4C4"/>
    <route id="bg207" edges="C2B2 B2B1 B1B0 B0C0 C0C1"/>
    <route id="bg208" edges="E1F1 F1F2 F2E2 E2D2 D2C2 C2B2 B2B3 B3C3"/>
    <route id="bg209" edges="A1A2 A2B2 B2B1 B1B0"/>
    <route id="bg210" edges="A3B3 B3C3 C3D3 D3E3"/>
    <route id="bg211" edges="E0F0 F0F1 F1E1 E1D1 D1D2 D2D3 D3C3"/>
    <route id="bg212" edges="D3E3 E3E2 E2D2 D2C2 C2B2 B2B3"/>
    <route id="bg213" edges="F0F1 F1F2 F2F3"/>
    <route id="bg214" edges="E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4A4"/>
    <route id="bg215" edges="A3B3 B3B2 B2C2 C2C3"/>
    <route id="bg216" edges="B0A0 A0A1 A1B1 B1B0 B0C0 C0D0 D0E0 E0E1"/>
    <route id="bg217" edges="E1D1 D1C1 C1C2 C2C3 C3D3"/>
    <route id="bg218" edges="E2D2 D2C2 C2C1 C1B1"/>
    <route id="bg219" edges="E3D3 D3D2 D2D1 D1D0 D0E0 E0F0 F0F1"/>
    <route id="bg220" edges="A2A1 A1B1 B1B2 B2C2 C2D2 D2E2 E2F2 F2F3 F3E3"/>
    <route id="bg221" edges="E0D0 D0C0 C0B0"/>
    <route id="bg222" edges="D3C3 C3B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    <route id="bg223" edges="F1E1 E1D1 D1C1 C1B1 B1A1 A1A0 A0B0"/>
    <route id="bg224" edges="D3E3 E3E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0A0 A0A1"/>
    <route id="bg225" edges="C2D2 D2D3 D3C3"/>
    <route id="bg226" edges="B3C3 C3C2 C2B2 B2B1 B1A1 A1A2"/>
    <route id="bg227" edges="D2D1 D1D0 D0C0 C0C1 C1D1"/>
    <route id="bg228" edges="F0F1 F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    <route id="bg229" edges="D2E2 E2E1 E1D1 D1C1 C1C0 C0B0 B0B1"/>
    <route id="bg230" edges="B4A4 A4A3 A3B3 B3C3 C3D3 D3E3 E3F3 F3F4 F4E4"/>
    <route id="bg231" edges="E2E3 E3F3 F3F2 F2F1 F1F0"/>
    <route id="bg232" edges="A0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3F2"/>
    <route id="bg233" edges="F2E2 E2D2 D2C2 C2B2 B2A2 A2A3"/>
    <route id="bg234" edges="B4A4 A4A3 A3A2 A2A1 A1B1 B1B0 B0A0"/>
    <route id="bg235" edges="B4C4 C4C3 C3C2 C2D2 D2E2"/>
    <route id="bg236" edges="A1A2 A2B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0F0 F0F1"/>
    <route id="bg237" edges="F2E2 E2D2 D2D3 D3E3"/>
    <route id="bg238" edges="F3F4 F4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1C1"/>
    <route id="bg239" edges="E4E3 E3D3 D3C3 C3B3 B3B2 B2A2 A2A3"/>
    <route id="bg240" edges="B1A1 A1A2 A2B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1F2"/>
    <route id="bg241" edges="D2D1 D1E1 E1E2 E2E3 E3E4"/>
    <route id="bg242" edges="C4D4 D4D3 D3D2 D2D1 D1E1 E1F1 F1F0"/>
    <route id="bg243" edges="B3C3 C3C2 C2B2 B2B1 B1A1 A1A2 A2B2"/>
    <route id="bg244" edges="A4A3 A3A2 A2B2"/>
    <route id="bg245" edges="F1F0 F0E0 E0D0 D0C0 C0B0 B0B1 B1C1"/>
    <route id="bg246" edges="D3C3 C3C2 C2D2 D2E2 E2E3"/>
    <route id="bg247" edges="E4D4 D4D3 D3D2 D2E2 E2F2 F2F1 F1E1"/>
    <route id="bg248" edges="B1B2 B2C2 C2C1 C1B1 B1A1 A1A2"/>
    <route id="bg249" edges="B3B4 B4C4 C4C3 C3C2 C2C1 C1C0 C0D0"/>
    <route id="bg250" edges="C2C3 C3B3 B3A3 A3A4 A4B4"/>
    <route id="bg251" edges="C0D0 D0D1 D1E1 E1E2"/>
    <route id="bg252" edges="D4C4 C4B4 B4B3 B3A3 A3A4 A4B4"/>
    <route id="bg253" edges="C3B3 B3B2 B2C2 C2D2 D2D3 D3C3"/>
    <route id="bg254" edges="B2A2 A2A1 A1B1 B1B0 B0C0 C0D0 D0E0 E0F0"/>
    <route id="bg255" edges="F4F3 F3E3 E3D3"/>
    <route id="bg256" edges="B3B4 B4C4 C4C3 C3C2 C2D2 D2D3"/>
    <route id="bg257" edges="A1A2 A2B2 B2B1 B1B0 B0A0 A0A1"/>
    <route id="bg258" edges="D0E0 E0E1 E1D1 D1D0 D0C0 C0C1 C1D1"/>
    <route id="bg259" edges="C0C1 C1B1 B1B2 B2C2"/>
    <route id="bg260" edges="A1A2 A2B2 B2B3 B3A3 A3A2"/>
    <route id="bg261" edges="B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1F0"/>
    <route id="bg262" edges="E0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3"/>
    <route id="bg263" edges="F2F1 F1E1 E1D1 D1D2 D2D3 D3E3 E3E2"/>
    <route id="bg264" edges="C1D1 D1D2 D2C2"/>
    <route id="bg265" edges="C1B1 B1B2 B2B3 B3B4 B4A4 A4A3"/>
    <route id="bg266" edges="E0E1 E1D1 D1C1 C1C2 C2C3 C3D3"/>
    <route id="bg267" edges="E0D0 D0C0 C0C1 C1C2 C2C3 C3D3 D3D2"/>
    <route id="bg268" edges="E2D2 D2C2 C2B2 B2B1 B1A1"/>
    <route id="bg269" edges="D0C0 C0C1 C1B1 B1B0"/>
    <route id="bg270" edges="D1E1 E1E2 E2D2 D2C2 C2B2 B2B3 B3B4 B4A4 A4A3"/>
    <route id="bg271" edges="D1D2 D2E2 E2F2 F2F1 F1E1"/>
    <route id="bg272" edges="E1F1 F1F2 F2E2 E2D2 D2C2 C2B2 B2B3 B3A3 A3A2"/>
    <route id="bg273" edges="B4A4 A4A3 A3A2 A2B2 B2C2 C2D2 D2D3 D3C3"/>
    <route id="bg274" edges="B4C4 C4C3 C3B3 B3A3 A3A2 A2A1 A1B1"/>
    <route id="bg275" edges="E3D3 D3D2 D2D1 D1D0 D0E0 E0F0"/>
    <route id="bg276" edges="F3F2 F2E2 E2D2 D2D1 D1C1"/>
    <route id="bg277" edges="E0F0 F0F1 F1F2"/>
    <route id="bg278" edges="C1B1 B1B0 B0C0 C0C1 C1D1 D1E1 E1F1 F1F0"/>
    <route id="bg279" edges="E0E1 E1D1 D1C1 C1B1 B1B0 B0A0 A0A1"/>
    <route id="bg280" edges="B2A2 A2A3 A3B3 B3B4 B4C4 C4D4 D4E4 E4F4 F4F3"/>
    <route id="bg281" edges="E2D2 D2D1 D1E1 E1E2 E2F2"/>
    <route id="bg282" edges="B4C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1F2"/>
    <route id="bg283" edges="D0C0 C0C1 C1C2 C2C3 C3B3"/>
    <route id="bg284" edges="A2A3 A3B3 B3B2 B2C2 C2D2 D2D1"/>
    <route id="bg285" edges="D4C4 C4B4 B4B3 B3B2 B2B1 B1C1"/>
    <route id="bg286" edges="F2E2 E2E3 E3E4 E4F4"/>
    <route id="bg287" edges="D1D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    <route id="bg288" edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0B1"/>
    <route id="bg289" edges="B4B3 B3C3 C3C2"/>
    <route id="bg290" edges="D3E3 E3F3 F3F2 F2E2 E2E3"/>
    <route id="bg291" edges="D2D3 D3C3 C3B3 B3B2 B2B1 B1C1"/>
    <route id="bg292" edges="B3C3 C3C2 C2B2 B2B1 B1A1"/>
    <route id="bg293" edges="F1F2 F2F3 F3E3 E3E2 E2F2 F2F1 F1E1"/>
    <route id="bg294" edges="A1A0 A0B0 B0B1 B1B2 B2B3"/>
    <route id="bg295" edges="D1D2 D2C2 C2B2 B2B1 B1B0 B0A0 A0A1"/>
    <route id="bg296" edges="A4A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1 F1F0"/>
    <route id="bg297" edges="C2C1 C1B1 B1B2 B2C2"/>
    <route id="bg298" edges="B2A2 A2A1 A1B1 B1B0 B0C0 C0D0 D0E0 E0E1"/>
    <route id="bg299" edges="F2E2 E2E3 E3E4 E4D4 D4D3"/>
    <route id="bg300" edges="B3A3 A3A2 A2A1 A1B1 B1B0 B0C0 C0D0 D0D1"/>
    <route id="bg301" edges="D1D0 D0C0 C0C1 C1C2 C2C3 C3C4 C4D4 D4D3"/>
    <route id="bg302" edges="A3B3 B3B2 B2B1 B1A1 A1A2 A2B2"/>
    <route id="bg303" edges="C4D4 D4D3 D3C3 C3C2 C2C1 C1D1 D1D2"/>
    <route id="bg304" edges="E3E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2A2"/>
    <route id="bg305" edges="C4D4 D4D3 D3D2 D2E2 E2F2"/>
    <route id="bg306" edges="A4B4 B4B3 B3C3 C3C4"/>
    <route id="bg307" edges="A0B0 B0B1 B1C1 C1C2"/>
    <route id="bg308" edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3D2"/>
    <route id="bg309" edges="F3E3 E3E2 E2E1 E1D1 D1D2"/>
    <route id="bg310" edges="C1B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3F4"/>
    <route id="bg311" edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3C3 C3C4 C4B4"/>
    <route id="bg312" edges="B2B3 B3B4 B4C4 C4C3 C3B3"/>
    <route id="bg313" edges="D1E1 E1E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1A0"/>
    <route id="bg314" edges="A2A3 A3B3 B3C3 C3D3 D3E3 E3E2 E2D2"/>
    <route id="bg315" edges="B3B4 B4C4 C4D4 D4D3 D3C3 C3C4 C4B4"/>
    <route id="bg316" edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2E2 E2F2 F2F1"/>
    <route id="bg317" edges="D2C2 C2C3 C3D3 D3E3 E3E4 E4D4"/>
    <route id="bg318" edges="D3C3 C3C2 C2C1 C1B1"/>
    <route id="bg319" edges="A3B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1F1 F1F2"/>
    <route id="bg320" edges="F1F2 F2E2 E2D2 D2C2 C2B2 B2A2"/>
    <route id="bg321" edges="C3C4 C4D4 D4D3 D3D2 D2E2 E2E1 E1D1"/>
    <route id="bg322" edges="B0C0 C0C1 C1B1"/>
    <route id="bg323" edges="A2A1 A1B1 B1B0 B0C0 C0D0 D0E0 E0E1 E1D1"/>
    <route id="bg324" edges="B1C1 C1C2 C2D2 D2E2 E2F2 F2F3"/>
    <route id="bg325" edges="E4F4 F4F3 F3E3 E3D3 D3C3 C3B3 B3B2"/>
    <route id="bg326" edges="C4D4 D4D3 D3C3 C3C2 C2C1 C1B1 B1B2"/>
    <route id="bg327" edges="F1E1 E1D1 D1C1 C1C2 C2C3 C3B3 B3B2"/>
    <route id="bg328" edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3B4 B4C4"/>
    <route id="bg329" edges="D3D4 D4E4 E4E3 E3F3 F3F4"/>
    <route id="bg330" edges="E1F1 F1F2 F2E2 E2D2 D2C2 C2C3 C3B3 B3B2"/>
    <route id="bg331" edges="C1C2 C2B2 B2B3 B3A3"/>
    <route id="bg332" edges="C3C2 C2D2 D2D3 D3E3 E3F3 F3F2"/>
    <route id="bg333" edges="E3E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    <route id="bg334" edges="C3D3 D3E3 E3E4"/>
    <route id="bg335" edges="D3D4 D4C4 C4B4 B4B3 B3C3 C3C4"/>
    <route id="bg336" edges="E0F0 F0F1 F1E1 E1D1 D1C1 C1B1 B1B2 B2C2"/>
    <route id="bg337" edges="B2B1 B1C1 C1C2 C2C3 C3C4 C4B4 B4B3"/>
    <route id="bg338" edges="C3C4 C4B4 B4B3 B3A3 A3A4 A4B4"/>
    <route id="bg339" edges="A3A2 A2B2 B2C2 C2C3"/>
    <route id="bg340" edges="D0E0 E0E1 E1D1"/>
    <route id="bg341" edges="F2E2 E2D2 D2D1 D1C1 C1C2"/>
    <route id="bg342" edges="E2F2 F2F3 F3E3 E3E2 E2E1 E1F1"/>
    <route id="bg343" edges="B3A3 A3A2 A2B2 B2B3 B3B4"/>
    <route id="bg344" edges="D3E3 E3E2 E2D2 D2C2 C2C1"/>
    <route id="bg345" edges="B4C4 C4C3 C3D3 D3E3 E3E2"/>
    <route id="bg346" edges="C0B0 B0B1 B1C1 C1D1 D1E1 E1F1 F1F2 F2E2"/>
    <route id="bg347" edges="E3F3 F3F2 F2E2 E2D2 D2C2"/>
    <route id="bg348" edges="A3A4 A4B4 B4C4 C4D4"/>
    <route id="bg349" edges="D4C4 C4B4 B4B3 B3C3 C3C4"/>
    <route id="bg350" edges="C4C3 C3B3 B3A3 A3A2 A2B2"/>
    <route id="bg351" edges="D2D3 D3C3 C3B3 B3A3 A3A2 A2A1"/>
    <route id="bg352" edges="E3E2 E2D2 D2D1 D1C1"/>
    <route id="bg353" edges="E1E2 E2D2 D2D1 D1D0 D0E0 E0F0"/>
    <route id="bg354" edges="E0E1 E1D1 D1C1 C1C0"/>
    <route id="bg355" edges="C3C2 C2D2 D2D1 D1C1"/>
    <route id="bg356" edges="F4E4 E4E3 E3D3"/>
    <route id="bg357" edges="D1C1 C1C2 C2C3 C3D3 D3E3 E3E4"/>
    <route id="bg358" edges="F0F1 F1E1 E1D1 D1C1 C1C0 C0D0"/>
    <route id="bg359" edges="D2D1 D1C1 C1C0 C0B0 B0B1 B1C1"/>
    <route id="bg360" edges="A0B0 B0B1 B1C1 C1D1 D1E1 E1F1 F1F0"/>
    <route id="bg361" edges="C2B2 B2B1 B1C1 C1C2 C2D2"/>
    <route id="bg362" edges="A4A3 A3B3 B3C3 C3D3 D3E3 E3F3"/>
    <route id="bg363" edges="A4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1D0"/>
    <route id="bg364" edges="B2C2 C2C1 C1C0 C0B0"/>
    <route id="bg365" edges="E3E4 E4D4 D4D3 D3D2"/>
    <route id="bg366" edges="C1D1 D1D2 D2C2 C2B2 B2B3 B3A3 A3A2"/>
    <route id="bg367" edges="C1D1 D1E1 E1E2 E2D2 D2D1"/>
    <route id="bg368" edges="D1C1 C1C2 C2C3 C3C4 C4B4"/>
    <route id="bg369" edges="B2B3 B3C3 C3C2 C2D2 D2E2 E2F2 F2F1"/>
    <route id="bg370" edges="D0E0 E0F0 F0F1 F1E1"/>
    <route id="bg371" edges="B1B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3F2"/>
    <route id="bg372" edges="E1F1 F1F2 F2E2 E2D2 D2D1 D1D0"/>
    <route id="bg373" edges="A1A0 A0B0 B0B1 B1C1"/>
    <route id="bg374" edges="C4C3 C3B3 B3B2 B2B1 B1B0 B0A0 A0A1"/>
    <route id="bg375" edges="D1E1 E1E2 E2D2 D2D3 D3C3"/>
    <route id="bg376" edges="D2C2 C2C1 C1C0 C0B0 B0B1"/>
    <route id="bg377" edges="A3A2 A2A1 A1B1 B1B2"/>
    <route id="bg378" edges="A3B3 B3C3 C3D3 D3E3 E3E4"/>
    <route id="bg379" edges="C3B3 B3B2 B2B1 B1A1 A1A2"/>
    <route id="bg380" edges="C4C3 C3C2 C2C1 C1B1 B1B2"/>
    <route id="bg381" edges="C4D4 D4D3 D3E3 E3F3"/>
    <route id="bg382" edges="E2D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    <route id="bg383" edges="C1C0 C0B0 B0B1 B1C1"/>
    <route id="bg384" edges="C3C2 C2C1 C1B1"/>
    <route id="bg385" edges="E0F0 F0F1 F1E1 E1E0"/>
    <route id="bg386" edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3C2"/>
    <route id="bg387" edges="E3E2 E2D2 D2C2 C2B2 B2A2 A2A1 A1A0"/>
    <route id="bg388" edges="D3D4 D4C4 C4C3 C3C2 C2B2"/>
    <route id="bg389" edges="C1D1 D1D2 D2E2 E2F2 F2F1 F1E1"/>
    <route id="bg390" edges="A2A1 A1B1 B1C1 C1C0"/>
    <route id="bg391" edges="F4E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1B0 B0C0"/>
    <route id="bg392" edges="C2B2 B2B3 B3B4 B4C4 C4D4"/>
    <route id="bg393" edges="A3A4 A4B4 B4B3 B3A3 A3A2 A2A1 A1B1 B1B2"/>
    <route id="bg394" edges="B4C4 C4C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1F0"/>
    <route id="bg395" edges="E2E1 E1F1 F1F2 F2E2"/>
    <route id="bg396" edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1E1 E1F1"/>
    <route id="bg397" edges="B2B3 B3C3 C3C2 C2D2 D2D1 D1C1"/>
    <route id="bg398" edges="F3E3 E3D3 D3C3 C3B3 B3B4 B4A4 A4A3"/>
    <route id="bg399" edges="F2F3 F3E3 E3E4"/>
    <route id="bg400" edges="A4A3 A3B3 B3B2 B2A2 A2A3 A3A4 A4B4"/>
    <route id="bg401" edges="D3D2 D2C2 C2B2 B2B3 B3C3 C3C2"/>
    <route id="bg402" edges="E2D2 D2C2 C2B2 B2B1 B1B0"/>
    <route id="bg403" edges="D3D2 D2C2 C2B2 B2B1 B1A1 A1A2"/>
    <route id="bg404" edges="C3D3 D3D2 D2C2 C2B2 B2B3"/>
    <route id="bg405" edges="C3C4 C4B4 B4B3 B3B2 B2B1 B1B0"/>
    <route id="bg406" edges="A2B2 B2B1 B1B0 B0C0"/>
    <route id="bg407" edges="E2E1 E1D1 D1C1 C1B1"/>
    <route id="bg408" edges="B1B2 B2A2 A2A1 A1B1 B1B0"/>
    <route id="bg409" edges="C0D0 D0D1 D1C1 C1B1 B1B2 B2B3 B3B4"/>
    <route id="bg410" edges="D3D2 D2C2 C2C1 C1C0 C0D0 D0D1"/>
    <route id="bg411" edges="F1E1 E1D1 D1C1 C1C0"/>
    <route id="bg412" edges="E2E3 E3D3 D3C3 C3C2 C2C1 C1D1 D1D2"/>
    <route id="bg413" edges="B4C4 C4C3 C3B3 B3B4 B4A4 A4A3"/>
    <route id="bg414" edges="B3A3 A3A4 A4B4 B4B3 B3B2"/>
    <route id="bg415" edges="F4E4 E4E3 E3E2 E2E1 E1F1 F1F0 F0E0"/>
    <route id="bg416" edges="D2D3 D3C3 C3C2 C2C1 C1D1 D1D0 D0C0"/>
    <route id="bg417" edges="B1A1 A1A2 A2B2 B2B3"/>
    <route id="bg418" edges="C1D1 D1D2 D2C2 C2C3 C3B3"/>
    <route id="bg419" edges="B1B2 B2C2 C2C1 C1C0 C0D0 D0E0 E0E1"/>
    <route id="bg420" edges="F1E1 E1D1 D1C1 C1B1 B1B2 B2A2"/>
    <route id="bg421" edges="A2A1 A1B1 B1B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3F2"/>
    <route id="bg422" edges="D1D0 D0C0 C0B0 B0B1 B1A1 A1A2 A2B2"/>
    <route id="bg423" edges="C1D1 D1D2 D2C2 C2B2 B2A2 A2A3"/>
    <route id="bg424" edges="E1E0 E0D0 D0C0 C0C1 C1C2 C2B2 B2B1"/>
    <route id="bg425" edges="E4D4 D4D3 D3D2 D2D1 D1D0 D0E0 E0F0 F0F1"/>
    <route id="bg426" edges="C2C1 C1B1 B1B2 B2B3 B3A3"/>
    <route id="bg427" edges="B3A3 A3A2 A2B2 B2B3 B3C3 C3D3 D3E3 E3E2"/>
    <route id="bg428" edges="E0E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4"/>
    <route id="bg429" edges="F2F1 F1E1 E1E2 E2E3 E3E4 E4F4 F4F3"/>
    <route id="bg430" edges="A4A3 A3B3 B3C3 C3D3"/>
    <route id="bg431" edges="B4C4 C4D4 D4E4 E4F4 F4F3 F3E3"/>
    <route id="bg432" edges="C3C4 C4D4 D4D3 D3D2 D2D1 D1E1 E1F1 F1F0 F0E0"/>
    <route id="bg433" edges="C2C3 C3B3 B3B2 B2C2"/>
    <route id="bg434" edges="F1E1 E1D1 D1C1 C1B1 B1B2 B2B3"/>
    <route id="bg435" edges="F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    <route id="bg436" edges="B3B2 B2A2 A2A1"/>
    <route id="bg437" edges="B0C0 C0C1 C1B1 B1B2"/>
    <route id="bg438" edges="E3F3 F3F2 F2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0A0"/>
    <route id="bg439" edges="D4D3 D3D2 D2D1 D1E1 E1F1 F1F2"/>
    <route id="bg440" edges="E4E3 E3D3 D3C3 C3C4 C4D4 D4D3"/>
    <route id="bg441" edges="C4C3 C3C2 C2C1 C1D1 D1E1 E1F1 F1F2"/>
    <route id="bg442" edges="E3F3 F3F2 F2F1 F1E1 E1E2 E2F2"/>
    <route id="bg443" edges="C3D3 D3D2 D2C2 C2C3 C3C4 C4D4"/>
    <route id="bg444" edges="C2D2 D2D3 D3E3 E3F3 F3F2"/>
    <route id="bg445" edges="E2D2 D2C2 C2B2 B2A2 A2A3 A3A4 A4B4"/>
    <route id="bg446" edges="C0D0 D0D1 D1D2 D2D3 D3E3"/>
    <route id="bg447" edges="E1E2 E2D2 D2C2 C2B2 B2B1 B1A1 A1A2 A2B2"/>
    <route id="bg448" edges="D2D1 D1C1 C1C0 C0D0"/>
    <route id="bg449" edges="A1B1 B1B2 B2B3 B3C3 C3C4 C4B4 B4B3"/>
    <route id="bg450" edges="B1C1 C1C2 C2C3 C3D3 D3E3 E3F3 F3F4"/>
    <route id="bg451" edges="B4A4 A4A3 A3B3 B3C3 C3D3 D3D4"/>
    <route id="bg452" edges="C1C2 C2B2 B2B1 B1C1 C1D1"/>
    <route id="bg453" edges="A2A3 A3B3 B3C3 C3D3 D3D4"/>
    <route id="bg454" edges="B2A2 A2A1 A1B1 B1C1 C1C0 C0B0"/>
    <route id="bg455" edges="B3A3 A3A2 A2B2 B2B1 B1A1 A1A2"/>
    <route id="bg456" edges="D4C4 C4C3 C3C2 C2D2 D2E2 E2E3 E3D3"/>
    <route id="bg457" edges="C3D3 D3E3 E3F3 F3F2"/>
    <route id="bg458" edges="B2C2 C2C1 C1B1 B1B0 B0A0 A0A1"/>
    <route id="bg459" edges="D2D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4B4"/>
    <route id="bg460" edges="C1B1 B1B2 B2C2 C2C3 C3B3"/>
    <route id="bg461" edges="C3D3 D3D2 D2C2 C2B2 B2B1 B1A1 A1A2 A2B2"/>
    <route id="bg462" edges="E3D3 D3C3 C3B3 B3B2 B2B1 B1A1 A1A2"/>
    <route id="bg463" edges="F3F2 F2E2 E2D2 D2C2 C2C1 C1C0 C0B0 B0B1"/>
    <route id="bg464" edges="F1E1 E1D1 D1C1 C1C2 C2D2"/>
    <route id="bg465" edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1E1 E1F1"/>
    <route id="bg466" edges="B4C4 C4C3 C3B3 B3A3 A3A4 A4B4"/>
    <route id="bg467" edges="A4B4 B4B3 B3C3 C3D3 D3E3 E3E2 E2D2"/>
    <route id="bg468" edges="A3A2 A2A1 A1B1 B1C1 C1C2 C2B2"/>
    <route id="bg469" edges="A3A4 A4B4 B4B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0F0"/>
    <route id="bg470" edges="C3B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0E0 E0F0 F0F1"/>
    <route id="bg471" edges="E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1A1 A1A2"/>
    <route id="bg472" edges="F4F3 F3E3 E3D3 D3C3 C3C2"/>
    <route id="bg473" edges="E3F3 F3F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3A4"/>
    <route id="bg474" edges="E3F3 F3F2 F2E2 E2D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    <route id="bg475" edges="A3A4 A4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1D0"/>
    <route id="bg476" edges="E3D3 D3C3 C3C4 C4D4"/>
    <route id="bg477" edges="D1D2 D2C2 C2C1 C1B1 B1B2"/>
    <route id="bg478" edges="C0C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4B4"/>
    <route id="bg479" edges="D1D0 D0E0 E0E1 E1E2 E2E3 E3D3"/>
    <route id="bg480" edges="E3D3 D3C3 C3C2 C2C1 C1D1"/>
    <route id="bg481" edges="A2A1 A1B1 B1B0 B0A0 A0A1"/>
    <route id="bg482" edges="A1A0 A0B0 B0C0 C0D0 D0E0"/>
    <route id="bg483" edges="B4A4 A4A3 A3B3 B3C3 C3D3 D3E3"/>
    <route id="bg484" edges="C3D3 D3E3 E3E2 E2D2"/>
    <route id="bg485" edges="B4A4 A4A3 A3A2 A2B2 B2B1"/>
    <route id="bg486" edges="F4E4 E4D4 D4C4 C4C3 C3C2 C2B2 B2B3"/>
    <route id="bg487" edges="F4F3 F3F2 F2E2 E2E3 E3F3 F3F4"/>
    <route id="bg488" edges="B2B3 B3B4 B4C4 C4D4 D4E4 E4F4 F4F3"/>
    <route id="bg489" edges="D3E3 E3E2 E2E1 E1E0 E0F0 F0F1"/>
    <route id="bg490" edges="F0F1 F1E1 E1D1 D1C1 C1C2 C2D2"/>
    <route id="bg491" edges="C2D2 D2D3 D3D4 D4E4 E4F4"/>
    <route id="bg492" edges="B1B2 B2B3 B3B4 B4A4 A4A3"/>
    <route id="bg493" edges="E3E4 E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1A1 A1A2"/>
    <route id="bg494" edges="D3D4 D4C4 C4C3 C3C2 C2C1 C1B1 B1B2"/>
    <route id="bg495" edges="C2C3 C3B3 B3A3 A3A2 A2B2 B2B3"/>
    <route id="bg496" edges="E1E0 E0D0 D0D1 D1E1 E1F1 F1F0 F0E0"/>
    <route id="bg497" edges="A0B0 B0B1 B1A1 A1A2 A2A3 A3B3 B3B2"/>
    <route id="bg498" edges="E0D0 D0C0 C0B0 B0B1 B1A1 A1A0 A0B0"/>
    <route id="bg499" edges="D0D1 D1E1 E1E0 E0F0 F0F1"/>
    <route id="bg500" edges="C4D4 D4D3 D3D2 D2C2 C2C3"/>
    <route id="bg501" edges="C3D3 D3D2 D2C2 C2B2 B2B1 B1A1 A1A2"/>
    <route id="bg502" edges="B0B1 B1C1 C1D1 D1D0 D0C0 C0C1"/>
    <route id="bg503" edges="A1B1 B1B2 B2C2 C2C3"/>
    <route id="bg504" edges="B0B1 B1B2 B2B3 B3B4"/>
    <route id="bg505" edges="D0E0 E0E1 E1E2"/>
    <route id="bg506" edges="D3C3 C3B3 B3B4 B4C4"/>
    <route id="bg507" edges="D4E4 E4E3 E3D3 D3C3 C3B3 B3A3 A3A4"/>
    <route id="bg508" edges="B0B1 B1B2 B2B3 B3B4 B4C4 C4D4"/>
    <route id="bg509" edges="A3B3 B3B2 B2C2 C2D2 D2E2 E2F2 F2F3 F3E3"/>
    <route id="bg510" edges="E0D0 D0C0 C0B0 B0B1 B1B2 B2B3"/>
    <route id="bg511" edges="D3C3 C3B3 B3B2 B2B1 B1C1 C1C2"/>
    <route id="bg512" edges="B3B2 B2B1 B1A1 A1A2 A2B2 B2B3"/>
    <route id="bg513" edges="A4B4 B4B3 B3B2 B2B1 B1C1 C1C0"/>
    <route id="bg514" edges="C4C3 C3C2 C2D2 D2D1"/>
    <route id="bg515" edges="B2B1 B1C1 C1C2 C2C3 C3C4 C4D4 D4E4 E4F4"/>
    <route id="bg516" edges="A0A1 A1B1 B1B0 B0C0 C0D0 D0E0 E0F0"/>
    <route id="bg517" edges="E3F3 F3F2 F2E2 E2D2 D2C2 C2C3"/>
    <route id="bg518" edges="B3B2 B2C2 C2D2 D2E2 E2F2 F2F1"/>
    <route id="bg519" edges="B3B4 B4C4 C4C3 C3C2 C2C1 C1D1"/>
    <route id="bg520" edges="F1E1 E1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3A4"/>
    <route id="bg521" edges="D0D1 D1E1 E1E2"/>
    <route id="bg522" edges="A3A2 A2B2 B2B3 B3C3 C3D3 D3D2"/>
    <route id="bg523" edges="E2D2 D2D3 D3E3 E3F3"/>
    <route id="bg524" edges="F3F2 F2E2 E2D2 D2C2 C2C1 C1D1"/>
    <route id="bg525" edges="B1B2 B2C2 C2C1"/>
    <route id="bg526" edges="C4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E0 E0D0"/>
    <route id="bg527" edges="F4E4 E4E3 E3E2 E2E1 E1F1"/>
    <route id="bg528" edges="E3E2 E2D2 D2D3 D3C3"/>
    <route id="bg529" edges="A3A2 A2B2 B2B3 B3C3 C3D3 D3E3 E3F3 F3F4"/>
    <route id="bg530" edges="C3B3 B3B2 B2C2 C2D2 D2E2 E2F2 F2F3"/>
    <route id="bg531" edges="C1C2 C2B2 B2B1 B1C1 C1C0 C0B0 B0B1"/>
    <route id="bg532" edges="E1F1 F1F2 F2E2 E2E3 E3E4 E4D4"/>
    <route id="bg533" edges="F3F4 F4E4 E4D4 D4C4 C4C3 C3C2"/>
    <route id="bg534" edges="E3F3 F3F2 F2E2 E2D2 D2C2 C2B2 B2B3 B3C3"/>
    <route id="bg535" edges="A2A3 A3B3 B3B2 B2C2 C2D2 D2D1 D1C1"/>
    <route id="bg536" edges="C0D0 D0D1 D1D2 D2E2"/>
    <route id="bg537" edges="D2D1 D1C1 C1C0 C0D0 D0D1"/>
    <route id="bg538" edges="F3E3 E3D3 D3C3 C3C2 C2C1 C1C0 C0D0"/>
    <route id="bg539" edges="B3C3 C3C2 C2B2 B2B1 B1C1"/>
    <route id="bg540" edges="A1A2 A2A3 A3B3 B3B4"/>
    <route id="bg541" edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3A3 A3A2"/>
    <route id="bg542" edges="D3E3 E3E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0C0"/>
    <route id="bg543" edges="E3E4 E4D4 D4C4 C4C3 C3C2 C2C1 C1B1 B1B2"/>
    <route id="bg544" edges="E0D0 D0D1 D1D2 D2D3"/>
    <route id="bg545" edges="B2A2 A2A1 A1B1 B1B2 B2C2 C2D2 D2E2 E2F2 F2F3 F3E3"/>
    <route id="bg546" edges="E4D4 D4C4 C4B4 B4B3 B3B2 B2B1 B1C1"/>
    <route id="bg547" edges="F1F2 F2E2 E2D2 D2D3 D3C3 C3C2"/>
    <route id="bg548" edges="F3F2 F2E2 E2D2 D2D3 D3C3"/>
    <route id="bg549" edges="A3B3 B3B2 B2B1 B1C1 C1D1 D1D0 D0C0"/>
    <route id="bg550" edges="E0D0 D0C0 C0B0 B0A0 A0A1"/>
    <route id="bg551" edges="C0B0 B0B1 B1B2 B2C2 C2D2 D2E2 E2E1"/>
    <route id="bg552" edges="B1A1 A1A2 A2A3 A3B3 B3B2 B2A2"/>
    <route id="bg553" edges="C1C2 C2B2 B2B1 B1B0 B0C0 C0C1"/>
    <route id="bg554" edges="B3B4 B4A4 A4A3"/>
    <route id="bg555" edges="C0C1 C1B1 B1B2 B2A2 A2A1"/>
    <route id="bg556" edges="D3D4 D4E4 E4E3 E3E2 E2E1 E1E0 E0D0"/>
    <route id="bg557" edges="E2F2 F2F3 F3E3"/>
    <route id="bg558" edges="C3B3 B3B2 B2A2"/>
    <route id="bg559" edges="E3F3 F3F2 F2E2 E2D2 D2C2 C2B2 B2B3 B3A3 A3A2"/>
    <route id="bg560" edges="F2F3 F3E3 E3D3 D3C3 C3B3 B3B2 B2A2"/>
    <route id="bg561" edges="B4C4 C4C3 C3C2 C2C1 C1D1 D1D0 D0C0"/>
    <route id="bg562" edges="C0D0 D0D1 D1E1 E1F1 F1F2"/>
    <route id="bg563" edges="D2D1 D1C1 C1C2 C2C3 C3B3"/>
    <route id="bg564" edges="A3A4 A4B4 B4C4 C4D4 D4E4 E4E3"/>
    <route id="bg565" edges="D1C1 C1B1 B1A1 A1A2 A2A3 A3A4 A4B4"/>
    <route id="bg566" edges="C4D4 D4D3 D3E3 E3E4"/>
    <route id="bg567" edges="C2C1 C1D1 D1D0 D0C0"/>
    <route id="bg568" edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3B4 B4C4 C4D4"/>
    <route id="bg569" edges="B1A1 A1A0 A0B0 B0C0 C0D0 D0E0 E0F0 F0F1"/>
    <route id="bg570" edges="D2D1 D1C1 C1B1 B1B0"/>
    <route id="bg571" edges="D0D1 D1D2 D2D3 D3E3 E3E2"/>
    <route id="bg572" edges="E3F3 F3F2 F2E2 E2E3 E3E4 E4F4 F4F3"/>
    <route id="bg573" edges="D3C3 C3C2 C2C1"/>
    <route id="bg574" edges="C3D3 D3D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    <route id="bg575" edges="B2C2 C2C3 C3D3 D3E3 E3F3 F3F4 F4E4"/>
    <route id="bg576" edges="D3E3 E3E2 E2D2 D2C2 C2B2 B2B1 B1A1 A1A2"/>
    <route id="bg577" edges="B0C0 C0C1 C1C2 C2C3 C3D3 D3D2"/>
    <route id="bg578" edges="B1B2 B2C2 C2C1 C1D1 D1E1"/>
    <route id="bg579" edges="E4F4 F4F3 F3E3 E3D3 D3C3 C3B3 B3B4 B4A4"/>
    <route id="bg580" edges="C0D0 D0D1 D1D2 D2C2 C2C1 C1D1"/>
    <route id="bg581" edges="B2A2 A2A1 A1B1 B1B2 B2C2 C2D2 D2E2 E2E3 E3D3"/>
    <route id="bg582" edges="C1C2 C2C3 C3D3 D3E3 E3F3 F3F2"/>
    <route id="bg583" edges="C4B4 B4B3 B3B2 B2B1 B1C1 C1D1 D1E1 E1E2"/>
    <route id="bg584" edges="B2B1 B1C1 C1C0 C0B0"/>
    <route id="bg585" edges="D0D1 D1C1 C1C2 C2C3 C3C4 C4D4"/>
    <route id="bg586" edges="A1A0 A0B0 B0B1 B1A1 A1A2 A2A3 A3B3 B3B2"/>
    <route id="bg587" edges="D3C3 C3C4 C4D4 D4E4"/>
    <route id="bg588" edges="C1C2 C2C3 C3D3 D3D4"/>
    <route id="bg589" edges="B1B0 B0C0 C0C1 C1D1 D1E1 E1E0"/>
    <route id="bg590" edges="A2B2 B2B1 B1B0 B0C0 C0D0 D0E0"/>
    <route id="bg591" edges="F3F2 F2E2 E2D2 D2C2 C2B2 B2B1 B1B0 B0A0"/>
    <route id="bg592" edges="C1B1 B1B2 B2B3 B3B4 B4C4 C4D4 D4E4"/>
    <route id="bg593" edges="D4C4 C4C3 C3B3 B3B4 B4C4 C4D4"/>
    <route id="bg594" edges="D3C3 C3C2 C2D2 D2D1"/>
    <route id="bg595" edges="A1A0 A0B0 B0B1 B1C1 C1D1"/>
    <route id="bg596" edges="A3B3 B3B2 B2B1 B1C1 C1D1"/>
    <route id="bg597" edges="F2F1 F1F0 F0E0 E0E1 E1F1 F1F2"/>
    <route id="bg598" edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3C3 C3C4"/>
    <route id="bg599" edges="B3C3 C3C2 C2B2 B2A2 A2A1 A1A0"/>
</routes>
