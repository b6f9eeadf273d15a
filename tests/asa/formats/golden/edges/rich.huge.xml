<?xml version='1.0' encoding='UTF-8'?>
<gestures version="1" duration="3.7160">
  <meta name="model" value="édge"/>
  <meta name="seed" value="17"/>
  <text>Grüße, 世界! Naïve café — “quoted” &amp; &lt;tagged&gt; 🙂 done.</text>
  <words>
    <word text="Grüße" start="0.1000" end="0.4613" char-start="0" char-end="5"/>
    <word text="世界" start="0.4935" end="0.7829" char-start="7" char-end="9"/>
    <word text="Naïve" start="0.8565" end="1.0603" char-start="11" char-end="16"/>
    <word text="café" start="1.1374" end="1.3945" char-start="17" char-end="21"/>
    <word text="“quoted”" start="1.5167" end="1.8508" char-start="24" char-end="32"/>
    <word text="&amp;" start="1.8539" end="2.0674" char-start="33" char-end="34"/>
    <word text="&lt;tagged&gt;" start="2.1882" end="2.3592" char-start="35" char-end="43"/>
    <word text="🙂" start="2.5587" end="2.9168" char-start="44" char-end="45"/>
    <word text="done" start="2.9241" end="3.2160" char-start="46" char-end="50"/>
  </words>
  <gesture type="swing" direction="left" amplitude="5.920" start="0.0082" end="0.5287" peak="0.5287"/>
  <gesture type="nod" direction="down-right" amplitude="4.487" start="0.0192" end="0.3658" peak="0.1925"/>
  <gesture type="nod" direction="up-down" amplitude="1.979" start="0.0202" end="0.3097" peak="0.0685" cycles="3" decay="0.2500"/>
  <gesture type="gaze" direction="up" amplitude="8.000" start="0.1000" end="0.6000" peak="0.3500"/>
  <gesture type="nod" direction="down-right" amplitude="4.690" start="0.1266" end="0.7654" peak="0.4460"/>
  <gesture type="blink" direction="both" amplitude="0.300" start="0.2000" end="0.4200" peak="0.3100"/>
  <gesture type="nod" direction="down-right" amplitude="5.386" start="0.2267" end="0.6865" peak="0.4566"/>
  <gesture type="nod" direction="down-right" amplitude="11.678" start="0.2451" end="0.6678" peak="0.4565"/>
  <gesture type="nod" direction="down-right" amplitude="0.207" start="0.3535" end="1.0078" peak="0.6806"/>
  <gesture type="swing" direction="left" amplitude="10.151" start="0.3842" end="1.0253" peak="1.0253"/>
  <gesture type="gaze" direction="down" amplitude="9.000" start="0.4000" end="0.9000" peak="0.6500"/>
  <gesture type="brow-raise" direction="both" amplitude="0.370" start="0.4500" end="0.6700" peak="0.5600"/>
  <gesture type="swing" direction="left" amplitude="6.227" start="0.4687" end="1.0193" peak="1.0193"/>
  <gesture type="nod" direction="left-right" amplitude="3.119" start="0.4959" end="0.9650" peak="0.7305"/>
  <gesture type="nod" direction="up-down" amplitude="0.000" start="0.5000" end="0.9000" peak="0.7000"/>
  <gesture type="nod" direction="up-down" amplitude="4.885" start="0.5037" end="0.7085" peak="0.6061"/>
  <gesture type="swing" direction="left" amplitude="9.532" start="0.5801" end="1.0062" peak="1.0062"/>
  <gesture type="swing" direction="left" amplitude="10.344" start="0.5924" end="0.9716" peak="0.9716"/>
  <gesture type="nod" direction="down-right" amplitude="0.766" start="0.6145" end="0.9747" peak="0.7946"/>
  <gesture type="swing" direction="left" amplitude="2.986" start="0.6648" end="0.9066" peak="0.9066"/>
  <gesture type="nod" direction="left-right" amplitude="0.524" start="0.6691" end="0.9787" peak="0.8239"/>
  <gesture type="swing" direction="left" amplitude="7.923" start="0.6906" end="1.2200" peak="1.2200"/>
  <gesture type="frown" direction="both" amplitude="0.440" start="0.7000" end="0.9200" peak="0.8100"/>
  <gesture type="gaze" direction="left" amplitude="10.000" start="0.7000" end="1.2000" peak="0.9500"/>
  <gesture type="swing" direction="left" amplitude="4.117" start="0.9062" end="1.1919" peak="1.1919"/>
  <gesture type="blink" direction="both" amplitude="0.510" start="0.9500" end="1.1700" peak="1.0600"/>
  <gesture type="swing" direction="left" amplitude="11.552" start="0.9735" end="1.3828" peak="1.3828"/>
  <gesture type="gaze" direction="right" amplitude="11.000" start="1.0000" end="1.5000" peak="1.2500"/>
  <gesture type="nod" direction="left-right" amplitude="6.789" start="1.0171" end="1.7127" peak="1.3649"/>
  <gesture type="swing" direction="left" amplitude="6.746" start="1.0476" end="1.2528" peak="1.2528"/>
  <gesture type="swing" direction="left" amplitude="5.420" start="1.0646" end="1.5566" peak="1.5566"/>
  <gesture type="swing" direction="left" amplitude="11.508" start="1.1184" end="1.3196" peak="1.3196"/>
  <gesture type="brow-raise" direction="both" amplitude="0.580" start="1.2000" end="1.4200" peak="1.3100"/>
  <gesture type="swing" direction="left" amplitude="10.900" start="1.2066" end="1.4295" peak="1.4295"/>
  <gesture type="nod" direction="up-down" amplitude="9.741" start="1.2095" end="1.7473" peak="1.2991" cycles="3" decay="0.2500"/>
  <gesture type="swing" direction="left" amplitude="4.383" start="1.2943" end="1.6281" peak="1.6281"/>
  <gesture type="gaze" direction="up-left" amplitude="12.000" start="1.3000" end="1.8000" peak="1.5500"/>
  <gesture type="swing" direction="left" amplitude="5.423" start="1.3471" end="1.8306" peak="1.8306"/>
  <gesture type="swing" direction="left" amplitude="1.241" start="1.3579" end="1.7505" peak="1.7505"/>
  <gesture type="swing" direction="left" amplitude="6.507" start="1.3973" end="1.9240" peak="1.9240"/>
  <gesture type="swing" direction="left" amplitude="4.175" start="1.4272" end="2.0480" peak="2.0480"/>
  <gesture type="frown" direction="both" amplitude="0.650" start="1.4500" end="1.6700" peak="1.5600"/>
  <gesture type="nod" direction="down-right" amplitude="3.546" start="1.4978" end="1.7034" peak="1.5321" cycles="3" decay="0.2500"/>
  <gesture type="nod" direction="up-down" amplitude="7.559" start="1.5006" end="1.8401" peak="1.6704"/>
  <gesture type="nod" direction="up-down" amplitude="1.137" start="1.5248" end="2.0106" peak="1.7677"/>
  <gesture type="nod" direction="up-down" amplitude="0.265" start="1.5981" end="2.0503" peak="1.8242"/>
  <gesture type="gaze" direction="up-right" amplitude="13.000" start="1.6000" end="2.1000" peak="1.8500"/>
  <gesture type="nod" direction="left-right" amplitude="2.991" start="1.6006" end="1.8453" peak="1.7230"/>
  <gesture type="blink" direction="both" amplitude="0.720" start="1.7000" end="1.9200" peak="1.8100"/>
  <gesture type="swing" direction="left" amplitude="4.621" start="1.7121" end="2.3124" peak="2.3124"/>
  <gesture type="nod" direction="up-down" amplitude="8.763" start="1.7300" end="2.2797" peak="2.0048"/>
  <gesture type="nod" direction="left-right" amplitude="8.593" start="1.8007" end="2.2761" peak="1.8799" cycles="3" decay="0.2500"/>
  <gesture type="swing" direction="left" amplitude="5.300" start="1.8116" end="2.1338" peak="2.1338"/>
  <gesture type="nod" direction="up-down" amplitude="3.175" start="1.8166" end="2.1833" peak="2.0000"/>
  <gesture type="swing" direction="left" amplitude="7.146" start="1.8186" end="2.4648" peak="2.4648"/>
  <gesture type="nod" direction="left-right" amplitude="2.769" start="1.8419" end="2.3018" peak="2.0719"/>
  <gesture type="swing" direction="left" amplitude="4.986" start="1.8861" end="2.5080" peak="2.5080"/>
  <gesture type="gaze" direction="down-left" amplitude="14.000" start="1.9000" end="2.4000" peak="2.1500"/>
  <gesture type="swing" direction="left" amplitude="1.874" start="1.9296" end="2.5668" peak="2.5668"/>
  <gesture type="brow-raise" direction="both" amplitude="0.790" start="1.9500" end="2.1700" peak="2.0600"/>
  <gesture type="nod" direction="down-right" amplitude="11.178" start="1.9644" end="2.5118" peak="2.0556" cycles="3" decay="0.2500"/>
  <gesture type="swing" direction="left" amplitude="1.781" start="1.9722" end="2.4729" peak="2.4729"/>
  <gesture type="swing" direction="left" amplitude="4.832" start="2.0472" end="2.6234" peak="2.6234"/>
  <gesture type="nod" direction="down-right" amplitude="5.020" start="2.0818" end="2.7496" peak="2.4157"/>
  <gesture type="swing" direction="left" amplitude="11.938" start="2.1499" end="2.7991" peak="2.7991"/>
  <gesture type="frown" direction="both" amplitude="0.860" start="2.2000" end="2.4200" peak="2.3100"/>
  <gesture type="gaze" direction="down-right" amplitude="15.000" start="2.2000" end="2.7000" peak="2.4500"/>
  <gesture type="nod" direction="left-right" amplitude="10.306" start="2.2216" end="2.5928" peak="2.4072"/>
  <gesture type="nod" direction="left-right" amplitude="6.631" start="2.2817" end="2.7186" peak="2.5001"/>
  <gesture type="nod" direction="up-down" amplitude="8.321" start="2.3057" end="2.6853" peak="2.4955"/>
  <gesture type="nod" direction="up-down" amplitude="7.504" start="2.5156" end="2.9434" peak="2.7295"/>
  <gesture type="nod" direction="left-right" amplitude="7.645" start="2.5201" end="3.1960" peak="2.6328" cycles="3" decay="0.2500"/>
  <gesture type="swing" direction="left" amplitude="6.896" start="2.5299" end="3.1464" peak="3.1464"/>
  <gesture type="nod" direction="left-right" amplitude="3.222" start="2.5511" end="3.2335" peak="2.8923"/>
  <gesture type="swing" direction="left" amplitude="1.890" start="2.6356" end="3.1081" peak="3.1081"/>
  <gesture type="swing" direction="left" amplitude="3.125" start="2.6369" end="3.0560" peak="3.0560"/>
  <gesture type="nod" direction="down-right" amplitude="4.814" start="2.6821" end="3.2895" peak="2.9858"/>
  <gesture type="swing" direction="left" amplitude="1.607" start="2.6951" end="3.3017" peak="3.3017"/>
</gestures>
